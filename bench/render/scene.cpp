// World geometry on a canvas (walls, solids, posts).
#include "bench/render/scene.hpp"

#include <algorithm>
#include <string>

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

void DrawScan(Canvas& canvas, const LaserScan& scan, const Pose2& laser_in_world, const std::vector<Rgba>& beam_colors,
              double size_px) {
  if (beam_colors.size() != scan.size())
    throw RenderError("DrawScan: " + std::to_string(scan.size()) + " beams but " + std::to_string(beam_colors.size()) +
                      " colours");
  std::vector<Eigen::Vector2d> pts;
  std::vector<Rgba> colors;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    pts.push_back(laser_in_world.Transform(scan.Point(i)));
    colors.push_back(beam_colors[i]);
  }
  canvas.DrawPoints(pts, colors, size_px);
}

void DrawScan(Canvas& canvas, const LaserScan& scan, const Pose2& laser_in_world, Rgba color, double size_px) {
  DrawScan(canvas, scan, laser_in_world, std::vector<Rgba>(scan.size(), color), size_px);
}

}  // namespace mwf::render
