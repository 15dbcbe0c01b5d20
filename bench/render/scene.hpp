// Drawing a world's static geometry (worlds/geometry.hpp) on a canvas, for scene pictures.
#pragma once

#include "bench/render/canvas.hpp"
#include "worlds/geometry.hpp"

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

}  // namespace mwf::render
