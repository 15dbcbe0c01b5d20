// Test helper: a tiny 2D world of wall segments and a laser ray caster over it (tests only).
#pragma once

#include <vector>

#include "core/slam/testing/segment_world.hpp"

namespace mwf::slam::graph::testing {

using slam::testing::AddBox;
using slam::testing::CastRay;
using slam::testing::Segment;

// A scan from a laser at `laser_pose` stamped `stamp_s` (beams beyond range_max are no-returns: +inf).
inline LaserScan MakeScan(const std::vector<Segment>& world, const Pose2& laser_pose, int beams, double fov_rad,
                          double range_max, double stamp_s) {
  LaserScan s = slam::testing::SimulateScan(world, laser_pose, beams, fov_rad, range_max);
  s.stamp_s = stamp_s;
  return s;
}

}  // namespace mwf::slam::graph::testing
