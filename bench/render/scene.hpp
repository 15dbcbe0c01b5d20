// Drawing a world's static geometry (sim/scenario/geometry.hpp) on a canvas, for scene pictures.
#pragma once

#include <vector>

#include "bench/render/canvas.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::render {

struct GeometryStyle {
  Rgba wall = colors::kBlack;
  double wall_width_px = 2.0;
  Rgba solid_fill = colors::kGrey;
  Rgba solid_outline = colors::kBlack;
  Rgba post = colors::kBlack;
  double post_min_radius_px = 1.5;  // posts are drawn at least this big so they stay visible
};

// The box holding every wall point, solid vertex and post disc.
Bounds GeometryBounds(const world::Geometry& geometry);
// Solids filled then outlined, walls as polylines, posts as discs.
void DrawGeometry(Canvas& canvas, const world::Geometry& geometry, const GeometryStyle& style = {});
// The valid returns of a scan as dots, beam i in beam_colors[i] (one colour per range; throws
// RenderError otherwise), the laser placed at laser_in_world; no-returns are skipped.
void DrawScan(Canvas& canvas, const LaserScan& scan, const Pose2& laser_in_world, const std::vector<Rgba>& beam_colors,
              double size_px = 2.0);
// Same, all beams in one colour.
void DrawScan(Canvas& canvas, const LaserScan& scan, const Pose2& laser_in_world, Rgba color, double size_px = 2.0);

}  // namespace mwf::render
