// Test helper: a polygonal room, exact laser scans of it (ray–segment intersection) and a noisy
// odometry path, for the RBPF tests and benchmarks. Not used by the filter itself.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::rbpf::testing {

struct Segment {
  Eigen::Vector2d a, b;
};

// An L-shaped 10 m × 8 m room with a pillar and a box, so no pose is ambiguous.
inline std::vector<Segment> AsymmetricRoom() {
  const std::vector<Eigen::Vector2d> outline = {{0, 0}, {10, 0}, {10, 5}, {6, 5}, {6, 8}, {0, 8}};
  std::vector<Segment> s;
  for (std::size_t i = 0; i < outline.size(); ++i) s.push_back({outline[i], outline[(i + 1) % outline.size()]});
  const std::vector<Eigen::Vector2d> pillar = {{3, 3}, {3.6, 3}, {3.6, 3.4}, {3, 3.4}};
  const std::vector<Eigen::Vector2d> box = {{7.5, 1.2}, {8.7, 1.2}, {8.7, 2.0}, {7.5, 2.0}};
  for (const auto* poly : {&pillar, &box})
    for (std::size_t i = 0; i < poly->size(); ++i) s.push_back({(*poly)[i], (*poly)[(i + 1) % poly->size()]});
  s.push_back({{1.0, 6.0}, {2.5, 7.0}});  // a slanted shelf
  return s;
}

// Range along a ray from `o` in direction `d` (unit) to the nearest segment, or +inf.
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

// A scan of `world` from laser pose `laser_in_world`: n beams over fov_rad, range limit range_max.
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

}  // namespace mwf::slam::rbpf::testing
