// A synthetic 1081-beam UTM-30LX-like scan of a room with walking people (two leg circles each)
// and static clutter, with per-beam leg labels: input for the tracking benchmark (tracking_bench.cpp)
// and for bench/eval_tracking/bag_run_test.cpp.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/types/laser_scan.hpp"

namespace mwf::tracking_bench {

struct Circle {
  Eigen::Vector2d centre;
  double radius_m;
  bool is_leg;
};

// Ray-casts circles and the walls of the box [-4, 9] × [-5, 5] (sensor at the origin).
inline LaserScan CastScan(const std::vector<Circle>& circles, double stamp_s, std::vector<bool>* beam_is_leg = nullptr) {
  LaserScan s;
  s.stamp_s = stamp_s;
  s.angle_min = -0.75 * M_PI;
  s.angle_increment = 0.25 * M_PI / 180.0;
  s.angle_max = s.angle_min + 1080 * s.angle_increment;
  s.scan_time_s = 0.025;
  s.range_min = 0.1;
  s.range_max = 30.0;
  s.ranges.assign(1081, 0.0f);
  if (beam_is_leg) beam_is_leg->assign(1081, false);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = s.Angle(i);
    const double dx = std::cos(a), dy = std::sin(a);
    double t = 1e9;
    if (dx > 1e-9) t = std::min(t, 9.0 / dx);
    if (dx < -1e-9) t = std::min(t, -4.0 / dx);
    if (dy > 1e-9) t = std::min(t, 5.0 / dy);
    if (dy < -1e-9) t = std::min(t, -5.0 / dy);
    bool leg = false;
    for (const Circle& c : circles) {
      const double b = dx * c.centre.x() + dy * c.centre.y();
      const double disc = b * b - (c.centre.squaredNorm() - c.radius_m * c.radius_m);
      if (disc < 0.0) continue;
      const double hit = b - std::sqrt(disc);
      if (hit > 0.0 && hit < t) {
        t = hit;
        leg = c.is_leg;
      }
    }
    s.ranges[i] = static_cast<float>(t);
    if (beam_is_leg) (*beam_is_leg)[i] = leg;
  }
  return s;
}

// Two people walking back and forth across the room (legs r = 0.06 m, gait swing) plus clutter:
// table legs and a pillar. k = scan index at 40 Hz.
inline std::vector<Circle> SceneAt(int k) {
  const double t = 0.025 * k;
  std::vector<Circle> c = {{{5.0, 3.0}, 0.03, false}, {{5.6, 3.0}, 0.03, false}, {{5.0, 3.8}, 0.03, false},
                           {{5.6, 3.8}, 0.03, false}, {{6.5, -3.0}, 0.3, false}, {{-2.0, 3.5}, 0.5, false}};
  for (int p = 0; p < 2; ++p) {
    const double phase = std::sin(0.4 * t + p * 1.7);
    const Eigen::Vector2d centre(2.0 + 4.0 * phase, p == 0 ? 1.0 : -1.5);
    const double swing = 0.15 * std::sin(2.0 * M_PI * t + p);
    c.push_back({centre + Eigen::Vector2d(swing, 0.12), 0.06, true});
    c.push_back({centre + Eigen::Vector2d(-swing, -0.12), 0.06, true});
  }
  return c;
}

}  // namespace mwf::tracking_bench
