// Test helper: UTM-30LX-like scans (270°, 0.25°, 1081 beams) for the follower's tests.
#pragma once

#include <cmath>

#include "core/types/laser_scan.hpp"

namespace mwf::follow::test_scans {

// Every beam at `far_m`, except beams within ±half_deg of straight ahead at `near_m`.
inline LaserScan ScanWithObstacleAhead(double near_m, double half_deg, double far_m = 20.0) {
  LaserScan s;
  s.angle_increment = 0.25 * M_PI / 180.0;
  s.angle_min = -135.0 * M_PI / 180.0;
  s.angle_max = s.angle_min + 1080 * s.angle_increment;
  s.range_min = 0.1;
  s.range_max = 30.0;
  for (int i = 0; i < 1081; ++i) {
    const double a = s.Angle(static_cast<std::size_t>(i)) * 180.0 / M_PI;
    s.ranges.push_back(static_cast<float>(std::abs(a) <= half_deg ? near_m : far_m));
  }
  return s;
}

// Open space: every beam at 25 m.
inline LaserScan OpenScan() { return ScanWithObstacleAhead(25.0, 0.0, 25.0); }

}  // namespace mwf::follow::test_scans
