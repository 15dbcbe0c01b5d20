// Exact ground-truth map: world geometry rasterised to the cells a 2-D laser can hit.
#include "bench/eval/geometry_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <stdexcept>

#include "sim/scenario/geometry_query.hpp"

namespace mwf::eval {
namespace {

// Marks every cell a densely sampled segment passes through (step ≤ resolution / 8).
void MarkSegment(OccupancyGrid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  // Sample count in 64 bits: a segment across a 4e8-cell grid needs more than INT_MAX samples.
  const auto n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(len / (g.resolution_m / 8.0))));
  for (std::int64_t i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / static_cast<double>(n));
    if (const auto c = g.WorldToCell(p)) g.at(c->x(), c->y()) = 1.0f;
  }
}

void MarkOutline(OccupancyGrid& g, const std::vector<Eigen::Vector2d>& pts, bool closed) {
  if (pts.size() == 1) {
    MarkSegment(g, pts[0], pts[0]);
    return;
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) MarkSegment(g, pts[i], pts[i + 1]);
  if (closed && pts.size() > 2) MarkSegment(g, pts.back(), pts.front());
}

}  // namespace

RasterExtent GeometryRasterExtent(const world::Geometry& geometry, double resolution_m, double margin_m) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
    throw std::invalid_argument("RasterizeGeometry: resolution_m must be a positive finite number, got " +
                                std::to_string(resolution_m));
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    throw std::invalid_argument("RasterizeGeometry: margin_m must be >= 0 and finite, got " + std::to_string(margin_m));
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  auto add = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& w : geometry.walls)
    for (const auto& p : w.points) add(p);
  for (const auto& s : geometry.solids)
    for (const auto& p : s.points) add(p);
  for (const auto& p : geometry.posts) {
    add(p.center - Eigen::Vector2d::Constant(p.radius_m));
    add(p.center + Eigen::Vector2d::Constant(p.radius_m));
  }
  if (lo.x() > hi.x()) throw std::invalid_argument("RasterizeGeometry: geometry '" + geometry.name + "' is empty");
  RasterExtent e;
  e.origin_x_m = std::floor((lo.x() - margin_m) / resolution_m) * resolution_m;
  e.origin_y_m = std::floor((lo.y() - margin_m) / resolution_m) * resolution_m;
  // Cell counts in double first: the extent of far-apart geometry does not fit an int.
  const double w = std::ceil((hi.x() + margin_m - e.origin_x_m) / resolution_m) + 1.0;
  const double h = std::ceil((hi.y() + margin_m - e.origin_y_m) / resolution_m) + 1.0;
  if (!(w * h <= kMaxRasterCells)) {  // also catches NaN / inf from non-finite input
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "%s: the ground-truth map of world '%s' would have %.3g x %.3g = %.3g cells at %g m "
                  "(at most %.0e): its geometry spans [%g, %g] x [%g, %g] m; keep the world compact or use a "
                  "coarser map resolution",
                  geometry.file.empty() ? "RasterizeGeometry" : geometry.file.c_str(), geometry.name.c_str(), w, h,
                  w * h, resolution_m, kMaxRasterCells, lo.x(), hi.x(), lo.y(), hi.y());
    throw std::invalid_argument(msg);
  }
  e.width = static_cast<int>(w);
  e.height = static_cast<int>(h);
  return e;
}

OccupancyGrid RasterizeGeometry(const world::Geometry& geometry, double resolution_m, double margin_m) {
  const RasterExtent e = GeometryRasterExtent(geometry, resolution_m, margin_m);
  const double ox = e.origin_x_m, oy = e.origin_y_m;
  const int w = e.width, h = e.height;
  OccupancyGrid g(resolution_m, Pose2{ox, oy, 0.0}, w, h);
  std::fill(g.cells.begin(), g.cells.end(), 0.0f);
  // Inside of solids: never seen by the laser.
  for (const auto& s : geometry.solids) {
    if (s.points.size() < 3) continue;
    Eigen::Vector2d slo = s.points[0], shi = s.points[0];
    for (const auto& p : s.points) {
      slo = slo.cwiseMin(p);
      shi = shi.cwiseMax(p);
    }
    const auto c0 = g.WorldToCell(slo), c1 = g.WorldToCell(shi);
    for (int iy = c0->y(); iy <= c1->y(); ++iy)
      for (int ix = c0->x(); ix <= c1->x(); ++ix)
        if (world::InsidePolygon(g.CellCenter(ix, iy), s.points)) g.at(ix, iy) = OccupancyGrid::kUnknown;
  }
  for (const auto& wall : geometry.walls) MarkOutline(g, wall.points, wall.closed);
  for (const auto& s : geometry.solids) MarkOutline(g, s.points, true);
  for (const auto& p : geometry.posts) {
    // The circle fits in the grid (< 4e8 cells), so its perimeter / (resolution / 8) fits an int.
    const int n = std::max(16, static_cast<int>(std::ceil(2.0 * M_PI * p.radius_m / (resolution_m / 8.0))));
    std::vector<Eigen::Vector2d> circle;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * i / n;
      circle.push_back(p.center + p.radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    MarkOutline(g, circle, true);
  }
  return g;
}

OccupancyGrid VisibleSurfaces(const OccupancyGrid& exact, const Eigen::Vector2d& seed_world) {
  const auto seed = exact.WorldToCell(seed_world);
  if (!seed || exact.at(seed->x(), seed->y()) != 0.0f)
    throw std::invalid_argument("VisibleSurfaces: the seed point is not in a free cell of the map");
  const int w = exact.width, h = exact.height;
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(w) * h, 0);
  std::vector<int> stack{seed->y() * w + seed->x()};
  reached[static_cast<std::size_t>(stack.back())] = 1;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    const int x = k % w, y = k / w;
    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int i = 0; i < 4; ++i) {
      if (!exact.Contains(nx[i], ny[i])) continue;
      const int j = ny[i] * w + nx[i];
      if (reached[static_cast<std::size_t>(j)] || exact.at(nx[i], ny[i]) != 0.0f) continue;
      reached[static_cast<std::size_t>(j)] = 1;
      stack.push_back(j);
    }
  }
  OccupancyGrid out = exact;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (exact.at(x, y) < 0.65f) continue;
      bool seen = false;
      for (int dy = -1; dy <= 1 && !seen; ++dy)
        for (int dx = -1; dx <= 1 && !seen; ++dx)
          seen = exact.Contains(x + dx, y + dy) && reached[static_cast<std::size_t>((y + dy) * w + x + dx)];
      if (!seen) out.at(x, y) = OccupancyGrid::kUnknown;
    }
  return out;
}

}  // namespace mwf::eval
