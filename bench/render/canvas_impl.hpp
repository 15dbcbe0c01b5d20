// Private to bench/render: the Canvas's OSMesa context, buffer and view, and triangle helpers
// in GL pixel coordinates (origin bottom-left, y up).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <Eigen/Core>
#include <vector>

#include "bench/render/canvas.hpp"

namespace mwf::render {

struct Canvas::Impl {
  OSMesaContext context = nullptr;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> buffer;  // RGBA, bottom row first (OSMesa's y-up layout)
  Eigen::Vector2d world_min{0.0, 0.0};
  double scale = 1.0;  // pixels per metre
  Eigen::Vector2d offset{0.0, 0.0};
  bool drawn = false;  // the buffer holds this canvas's pixels (restore them on a switch)

  ~Impl();
  // Makes this canvas's context current on the calling thread (throws RenderError on failure).
  void MakeCurrent();
  // World point → GL pixel coordinates (x right, y up from the bottom-left corner).
  Eigen::Vector2d ToGl(const Eigen::Vector2d& p) const { return (p - world_min) * scale + offset; }
};

namespace gl {
void SetColor(Rgba c);
// Filled disc of radius r (pixels) around c, as a triangle fan.
void Disc(const Eigen::Vector2d& c, double r);
// A segment a→b of width w (pixels) as one quad; nothing when a == b.
void Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w);
// Axis-aligned filled square of side s centred on c.
void Square(const Eigen::Vector2d& c, double s);
// Polyline of width w with round joins (discs at interior vertices when w > 1.5).
void Polyline(const std::vector<Eigen::Vector2d>& pts, double w, bool closed);
// Any simple polygon via the stencil buffer (even-odd fill).
void Polygon(const std::vector<Eigen::Vector2d>& pts);
}  // namespace gl

}  // namespace mwf::render
