// Exact, fast casting of a whole fan of laser beams against line segments and circles: each
// shape is projected into the sensor frame once, the beams its angular extent covers are found by
// index arithmetic, and only those beams are intersected with it (cost ~ shapes + beams × overlap
// instead of beams × tree traversal). Same results as casting every beam through Box2D (to float
// precision), about ten times faster.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/types/pose2.hpp"

namespace mwf::sim {

struct SweepSegment {
  Eigen::Vector2d a, b;  // world frame
  std::uintptr_t tag;
};

struct SweepCircle {
  Eigen::Vector2d center;  // world frame
  double radius_m;
  std::uintptr_t tag;
};

// A fan of beams at angles angle_min + k·increment (k < count) in the sensor frame.
class BeamFan {
 public:
  BeamFan(double angle_min_rad, double increment_rad, int count);
  int count() const { return count_; }
  double angle_min() const { return angle_min_; }
  double increment() const { return increment_; }
  double cos(int k) const { return cos_[static_cast<std::size_t>(k)]; }
  double sin(int k) const { return sin_[static_cast<std::size_t>(k)]; }

 private:
  double angle_min_, increment_;
  int count_;
  std::vector<double> cos_, sin_;
};

// Lowers ranges[k] (true distance, m) to the nearest hit of beam k from the sensor at `sensor`
// (world frame) with any segment or circle closer than ranges[k], setting tags[k] to its tag.
// Shapes entirely beyond max_range_m are skipped; a circle containing the sensor is ignored.
void SweepSegments(const BeamFan& fan, const Pose2& sensor, double max_range_m,
                   const std::vector<SweepSegment>& segments, double* ranges, std::uintptr_t* tags);
void SweepCircles(const BeamFan& fan, const Pose2& sensor, double max_range_m,
                  const std::vector<SweepCircle>& circles, double* ranges, std::uintptr_t* tags);

}  // namespace mwf::sim
