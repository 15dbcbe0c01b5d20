// A short history of odometry messages, interpolated at scan stamps (odometry at 50 Hz, scans at
// 40 Hz: the pose for a scan is taken at its own stamp, never "the latest").
#pragma once

#include <deque>
#include <optional>

#include "core/types/motion.hpp"

namespace mwf::pipeline {

class OdometryBuffer {
 public:
  explicit OdometryBuffer(double horizon_s = 2.0, double max_extrapolation_s = 0.1)
      : horizon_s_(horizon_s), max_extrapolation_s_(max_extrapolation_s) {}

  // Adds a message; one not later than the newest is dropped (returns false).
  bool Add(const Odometry& odom);
  // Odometry at `stamp_s`: interpolated between the two messages around it, or extrapolated with
  // the newest twist up to max_extrapolation_s past it. nullopt when the buffer is empty, the stamp
  // is older than the history, or too far past the newest message (stale odometry).
  std::optional<Odometry> At(double stamp_s) const;
  std::optional<double> LatestStamp() const;

 private:
  std::deque<Odometry> q_;
  double horizon_s_;
  double max_extrapolation_s_;
};

}  // namespace mwf::pipeline
