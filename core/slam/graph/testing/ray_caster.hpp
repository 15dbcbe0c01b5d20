// Test helper: a tiny 2D world of wall segments and a laser ray caster over it (tests only).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph::testing {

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

// Distance along the unit ray o + t·d to the first segment, or +inf.
inline double CastRay(const std::vector<Segment>& world, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world) {
    const Eigen::Vector2d e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12) continue;
    const Eigen::Vector2d w = s.a - o;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den;
    const double u = (w.x() * d.y() - w.y() * d.x()) / den;
    if (t > 0 && u >= 0 && u <= 1 && t < best) best = t;
  }
  return best;
}

// A scan from a laser at `laser_pose` (beams beyond range_max are no-returns: +inf).
inline LaserScan MakeScan(const std::vector<Segment>& world, const Pose2& laser_pose, int beams, double fov_rad,
                          double range_max, double stamp_s) {
  LaserScan s;
  s.stamp_s = stamp_s;
  s.angle_min = -fov_rad / 2;
  s.angle_increment = fov_rad / (beams - 1);
  s.angle_max = s.angle_min + (beams - 1) * s.angle_increment;
  s.range_min = 0.05;
  s.range_max = range_max;
  for (int i = 0; i < beams; ++i) {
    const double a = laser_pose.theta + s.angle_min + i * s.angle_increment;
    const double r = CastRay(world, laser_pose.Translation(), {std::cos(a), std::sin(a)});
    s.ranges.push_back(r <= range_max ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
  }
  return s;
}

}  // namespace mwf::slam::graph::testing
