// Test helper: absolute trajectory error after the best SE(2) alignment (tests only).
#pragma once

#include <cmath>
#include <vector>

#include "core/types/pose2.hpp"

namespace mwf::slam::graph::testing {

// RMSE of positions of `est` against `ref` (same length) after rigidly aligning est onto ref.
inline double AlignedAte(const std::vector<Pose2>& ref, const std::vector<Pose2>& est) {
  const std::size_t n = ref.size();
  if (n == 0 || est.size() != n) return -1.0;
  double rx = 0, ry = 0, ex = 0, ey = 0;
  for (std::size_t i = 0; i < n; ++i) rx += ref[i].x, ry += ref[i].y, ex += est[i].x, ey += est[i].y;
  rx /= n, ry /= n, ex /= n, ey /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = est[i].x - ex, ay = est[i].y - ey, bx = ref[i].x - rx, by = ref[i].y - ry;
    sxx += ax * bx + ay * by;
    sxy += ax * by - ay * bx;
  }
  const double th = std::atan2(sxy, sxx), c = std::cos(th), s = std::sin(th);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = est[i].x - ex, ay = est[i].y - ey;
    const double dx = c * ax - s * ay + rx - ref[i].x, dy = s * ax + c * ay + ry - ref[i].y;
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum / n);
}

}  // namespace mwf::slam::graph::testing
