// Test helper shared by the SLAM back ends' tests and benchmarks: a 2-D world of wall segments and
// exact laser scans of it (ray–segment intersection). Not used by any back end itself.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::testing {

struct Segment {
  Eigen::Vector2d a, b;
};

// Adds the four walls of the axis-aligned rectangle [x0, x1] × [y0, y1].
inline void AddBox(std::vector<Segment>& w, double x0, double y0, double x1, double y1) {
  w.push_back({{x0, y0}, {x1, y0}});
  w.push_back({{x1, y0}, {x1, y1}});
  w.push_back({{x1, y1}, {x0, y1}});
  w.push_back({{x0, y1}, {x0, y0}});
}

// Range along the unit ray o + t·d to the nearest segment, or +inf.
inline double CastRay(const std::vector<Segment>& world, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world) {
    const Eigen::Vector2d e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12) continue;
    const Eigen::Vector2d w = s.a - o;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den;
    const double u = (w.x() * d.y() - w.y() * d.x()) / den;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

// A scan of `world` from laser pose `laser_in_world`: n beams over fov_rad centred on the laser's
// x axis; beams beyond range_max are no-returns (+inf).
inline LaserScan SimulateScan(const std::vector<Segment>& world, const Pose2& laser_in_world, int n = 361,
                              double fov_rad = 2 * M_PI * 0.75, double range_max = 20.0) {
  LaserScan s;
  s.angle_min = -fov_rad / 2;
  s.angle_increment = fov_rad / (n - 1);
  s.angle_max = s.angle_min + (n - 1) * s.angle_increment;
  s.range_min = 0.05;
  s.range_max = range_max;
  for (int i = 0; i < n; ++i) {
    const double a = laser_in_world.theta + s.angle_min + i * s.angle_increment;
    const double r = CastRay(world, laser_in_world.Translation(), {std::cos(a), std::sin(a)});
    s.ranges.push_back(r <= range_max ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
  }
  return s;
}

}  // namespace mwf::slam::testing
