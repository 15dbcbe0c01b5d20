// Hand-made scans for the perception tests.
#pragma once

#include <cmath>
#include <vector>

#include "core/types/laser_scan.hpp"

namespace mwf::perception::testing {

// A scan of n beams from angle_min with increment inc (rad), every range set to `fill` (m),
// limits [0.05, 30] m.
inline LaserScan MakeScan(int n, double angle_min, double inc, float fill) {
  LaserScan s;
  s.angle_min = angle_min;
  s.angle_increment = inc;
  s.angle_max = angle_min + (n - 1) * inc;
  s.range_min = 0.05;
  s.range_max = 30.0;
  s.ranges.assign(static_cast<std::size_t>(n), fill);
  return s;
}

// Sets the ranges of beams whose ray meets the circle (centre (cx, cy), radius r) to the near hit.
inline void DrawCircle(LaserScan& s, double cx, double cy, double r) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = s.Angle(i);
    const double dx = std::cos(a), dy = std::sin(a);
    const double b = dx * cx + dy * cy;
    const double disc = b * b - (cx * cx + cy * cy - r * r);
    if (disc < 0.0) continue;
    const double t = b - std::sqrt(disc);
    if (t > 0.0 && t < s.ranges[i]) s.ranges[i] = static_cast<float>(t);
  }
}

}  // namespace mwf::perception::testing
