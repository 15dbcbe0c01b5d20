// A recording read into memory (a ROS bag, a CARMEN log: hw/recordings/), and its source for the
// Runner. Offline, the odometry at each scan is known before the run: a recording states it per scan
// (a CARMEN line's pose, bag odometry interpolated at the scan stamp by InterpolateOdometry, laser
// odometry, the identity for a scanner that stands still), so every source of odometry reaches the
// pipeline the same way.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/runner/source.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"

namespace mwf::runner {

struct Recording {
  SourceInfo info;
  std::vector<LaserScan> scans;          // in time order as recorded
  std::vector<Odometry> odom_at_scan;    // one per scan (pose NaN = missing), or empty = none
};

// The odometry-free cases: a scanner that does not move (identity pose at every scan).
void MakeStationary(Recording& recording);
// Laser odometry as the recording's odometry: every scan matched by the graph back end's local SLAM
// (core/slam/graph/laser_odometry.hpp) with the laser at info.laser_in_base, for recordings without
// wheel odometry, so that the world stands still in the tracking frame.
void UseLaserOdometry(Recording& recording);
// Gaussian noise on the odometry increments (k_t per metre, k_r per radian of motion, plus 0.02 rad
// per metre), seeded ("odometry_noise" stream): for experiments on drift. Missing poses stay missing.
void AddOdometryNoise(Recording& recording, std::uint64_t seed, double k_t, double k_r);

// Delivers a recording's scans, each with its stated odometry (Recording::odom_at_scan), or without
// (then the pipeline has none and skips them) when the recording has none.
class RecordingSource : public Source {
 public:
  explicit RecordingSource(const Recording& recording) : rec_(recording) {}
  const SourceInfo& Info() const override { return rec_.info; }
  void Run(EventHandler& handler) override;

 private:
  const Recording& rec_;
};

}  // namespace mwf::runner
