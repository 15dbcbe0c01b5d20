// World geometry on a canvas (walls, solids, posts).
#include "bench/render/scene.hpp"

#include <algorithm>

namespace mwf::render {

Bounds GeometryBounds(const world::Geometry& g) {
  Bounds b;
  for (const auto& w : g.walls)
    for (const auto& p : w.points) b.Add(p);
  for (const auto& s : g.solids)
    for (const auto& p : s.points) b.Add(p);
  for (const auto& p : g.posts) {
    b.Add(p.center - Eigen::Vector2d::Constant(p.radius_m));
    b.Add(p.center + Eigen::Vector2d::Constant(p.radius_m));
  }
  return b;
}

void DrawGeometry(Canvas& canvas, const world::Geometry& g, const GeometryStyle& style) {
  for (const auto& s : g.solids) {
    canvas.FillPolygon(s.points, style.solid_fill);
    canvas.DrawPolyline(s.points, style.solid_outline, 1.0, true);
  }
  for (const auto& w : g.walls) canvas.DrawPolyline(w.points, style.wall, style.wall_width_px, w.closed);
  const double min_r = style.post_min_radius_px / canvas.PixelsPerMetre();
  for (const auto& p : g.posts) canvas.FillCircle(p.center, std::max(p.radius_m, min_r), style.post);
}

}  // namespace mwf::render
