// Test helper: hand-made probability grids of wall segments with a Gaussian profile (tests only).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/slam/graph/probability_grid.hpp"
#include "core/slam/graph/range_data.hpp"
#include "core/slam/graph/testing/ray_caster.hpp"

namespace mwf::slam::graph::testing {

inline double DistanceToSegment(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (s.a + t * e - p).norm();
}

// Grid over [lo, hi] where P = 0.1 + 0.8·exp(-d²/(2σ²)), d = distance to the nearest wall.
inline ProbabilityGrid WallGrid(const std::vector<Segment>& walls, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                double res, double sigma_m) {
  ProbabilityGrid g(res, 0.1, 0.9);
  g.GrowToInclude(lo, hi);
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      double d = 1e9;
      for (const Segment& s : walls) d = std::min(d, DistanceToSegment(g.CellCenter(ix, iy), s));
      g.SetProbability(ix, iy, 0.1 + 0.8 * std::exp(-d * d / (2 * sigma_m * sigma_m)));
    }
  }
  return g;
}

// Points of a scan from `pose` (in the base frame, laser at the base origin).
inline PointCloud ScanPoints(const std::vector<Segment>& walls, const Pose2& pose, int beams, double fov_rad) {
  PointCloud out;
  for (int i = 0; i < beams; ++i) {
    const double a = -fov_rad / 2 + fov_rad * i / (beams - 1);
    const double r = CastRay(walls, pose.Translation(), {std::cos(pose.theta + a), std::sin(pose.theta + a)});
    if (std::isfinite(r) && r < 20) out.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return out;
}

// An irregular room: a 6 × 4 m box with a pillar and a notch, so every offset is observable.
inline std::vector<Segment> IrregularRoom() {
  std::vector<Segment> w;
  AddBox(w, 0, 0, 6, 4);
  AddBox(w, 3.5, 1.2, 4.1, 1.9);
  w.push_back({{1.0, 4.0}, {1.0, 3.2}});
  w.push_back({{1.0, 3.2}, {1.8, 3.2}});
  return w;
}

}  // namespace mwf::slam::graph::testing
