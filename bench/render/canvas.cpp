// Canvas: OSMesa context management, the world→pixel view and vector primitives.
#include "bench/render/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "bench/render/canvas_impl.hpp"

namespace mwf::render {
namespace {

constexpr int kMaxSidePx = 16384;  // Mesa's software renderbuffer limit

Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// ceil(x) clamped to [lo, hi] in double before the conversion, so any x (huge, inf, NaN → lo) is safe.
int ClampedCeil(double x, int lo, int hi) {
  const double c = std::ceil(x);
  if (!(c > lo)) return lo;
  return c < hi ? static_cast<int>(c) : hi;
}

bool Finite(const Bounds& b) { return b.min.allFinite() && b.max.allFinite() && b.Size().allFinite(); }

std::string BoundsText(const Bounds& b) {
  char s[160];
  std::snprintf(s, sizeof s, "[%g, %g] x [%g, %g] m", b.min.x(), b.max.x(), b.min.y(), b.max.y());
  return s;
}

}  // namespace

namespace gl {

void SetColor(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }

void Disc(const Eigen::Vector2d& c, double r) {
  if (!(r > 0.0) || !std::isfinite(r)) return;
  const int n = ClampedCeil(2.0 * M_PI * r / 2.0, 12, 256);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c.x(), c.y());
  for (int i = 0; i <= n; ++i) {
    const double a = 2.0 * M_PI * (i % n) / n;
    glVertex2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  glEnd();
}

void Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len <= 0.0 || w <= 0.0) return;
  const Eigen::Vector2d n = Perp(d / len) * (0.5 * w);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(a.x() + n.x(), a.y() + n.y());
  glVertex2d(b.x() + n.x(), b.y() + n.y());
  glVertex2d(b.x() - n.x(), b.y() - n.y());
  glVertex2d(a.x() - n.x(), a.y() - n.y());
  glEnd();
}

void Square(const Eigen::Vector2d& c, double s) {
  const double h = 0.5 * s;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c.x() - h, c.y() - h);
  glVertex2d(c.x() + h, c.y() - h);
  glVertex2d(c.x() + h, c.y() + h);
  glVertex2d(c.x() - h, c.y() + h);
  glEnd();
}

void Polyline(const std::vector<Eigen::Vector2d>& pts, double w, bool closed) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) Segment(pts[i], pts[(i + 1) % n], w);
  if (w <= 1.5) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i + 1 == n)) continue;
    Disc(pts[i], 0.5 * w);
  }
}

void Polygon(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 3) return;
  Eigen::Vector2d lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Pass 1: every fan triangle inverts the stencil bit; inside points end up odd.
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glBegin(GL_TRIANGLE_FAN);
  for (const auto& p : pts) glVertex2d(p.x(), p.y());
  glEnd();
  // Pass 2: colour where the bit is set.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(lo.x(), lo.y());
  glVertex2d(hi.x(), lo.y());
  glVertex2d(hi.x(), hi.y());
  glVertex2d(lo.x(), hi.y());
  glEnd();
  glDisable(GL_STENCIL_TEST);
}

}  // namespace gl

namespace {
// The canvas whose pixels the calling thread's current OSMesa framebuffer holds. Mesa shares one
// framebuffer between contexts of equal size, so switching canvases saves and restores pixels.
thread_local const void* g_current = nullptr;
}  // namespace

Canvas::Impl::~Impl() {
  if (g_current == this) g_current = nullptr;
  if (context) OSMesaDestroyContext(context);
}

void Canvas::Impl::MakeCurrent() {
  if (g_current == this && OSMesaGetCurrentContext() == context) return;
  if (g_current) glFinish();  // the previous canvas's pixels reach its own buffer
  if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw RenderError("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                      std::to_string(height) + " buffer");
  if (drawn) {  // restore this canvas's pixels into the (possibly shared) framebuffer
    glDisable(GL_BLEND);
    glWindowPos2i(0, 0);
    glDrawPixels(width, height, GL_RGBA, GL_UNSIGNED_BYTE, buffer.data());
    glEnable(GL_BLEND);
  }
  drawn = true;
  g_current = this;
}

Bounds GridBounds(const OccupancyGrid& grid) {
  Bounds b;
  b.Add(Eigen::Vector2d(grid.origin.x, grid.origin.y));
  b.Add(Eigen::Vector2d(grid.origin.x + grid.width * grid.resolution_m, grid.origin.y + grid.height * grid.resolution_m));
  return b;
}

Canvas::Canvas(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Canvas::Canvas(int width_px, int height_px, Rgba background) : impl_(std::make_unique<Impl>()) {
  if (width_px < 1 || height_px < 1 || width_px > kMaxSidePx || height_px > kMaxSidePx)
    throw RenderError("Canvas: size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                      " px is outside [1, " + std::to_string(kMaxSidePx) + "] per side");
  const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context)
    throw RenderError("OSMesa: cannot create an offscreen OpenGL context (OSMesaCreateContextAttribs "
                      "failed; is Mesa's libOSMesa with a software driver installed?)");
  impl_->width = width_px;
  impl_->height = height_px;
  impl_->buffer.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  impl_->MakeCurrent();
  glViewport(0, 0, width_px, height_px);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width_px, 0.0, height_px, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_DITHER);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  Clear(background);
  impl_->scale = 1.0;
}

Canvas Canvas::ForBounds(const Bounds& world, double pixels_per_m, int max_side_px, int margin_px, Rgba background) {
  if (world.Empty()) throw RenderError("Canvas::ForBounds: empty world bounds");
  if (!Finite(world)) throw RenderError("Canvas::ForBounds: world bounds " + BoundsText(world) + " are not finite");
  if (!(pixels_per_m > 0.0) || max_side_px < 1 || margin_px < 0 || margin_px > kMaxSidePx)
    throw RenderError("Canvas::ForBounds: pixels_per_m must be > 0, max_side_px >= 1, margin_px in [0, " +
                      std::to_string(kMaxSidePx) + "]");
  Bounds view = world;
  if (view.Size().x() <= 0.0 || view.Size().y() <= 0.0) view = view.Padded(0.5);
  const int usable_px = std::max(1, max_side_px - 2 * margin_px);
  const double usable = usable_px;
  const double ppm = std::min({pixels_per_m, usable / view.Size().x(), usable / view.Size().y()});
  if (!std::isfinite(ppm))
    throw RenderError("Canvas::ForBounds: world bounds " + BoundsText(view) + " are too small to scale to pixels");
  const int w = ClampedCeil(view.Size().x() * ppm - 1e-9, 1, usable_px) + 2 * margin_px;
  const int h = ClampedCeil(view.Size().y() * ppm - 1e-9, 1, usable_px) + 2 * margin_px;
  Canvas canvas(w, h, background);
  canvas.SetView(view, margin_px);
  return canvas;
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

int Canvas::width() const { return impl_->width; }
int Canvas::height() const { return impl_->height; }

void Canvas::SetView(const Bounds& world, int margin_px) {
  if (world.Empty()) throw RenderError("Canvas::SetView: empty world bounds");
  if (!Finite(world)) throw RenderError("Canvas::SetView: world bounds " + BoundsText(world) + " are not finite");
  const double uw = impl_->width - 2.0 * margin_px, uh = impl_->height - 2.0 * margin_px;
  if (uw <= 0.0 || uh <= 0.0) throw RenderError("Canvas::SetView: margin leaves no drawing area");
  const Eigen::Vector2d size = world.Size();
  double s = 0.0;
  if (size.x() > 0.0 && size.y() > 0.0) s = std::min(uw / size.x(), uh / size.y());
  else if (size.x() > 0.0) s = uw / size.x();
  else if (size.y() > 0.0) s = uh / size.y();
  else throw RenderError("Canvas::SetView: world bounds have zero size");
  // A view so small (or so large) that pixels per metre is not representable: nothing sensible to draw.
  if (!std::isfinite(s) || !(s > 0.0))
    throw RenderError("Canvas::SetView: world bounds " + BoundsText(world) + " give " + std::to_string(s) +
                      " pixels per metre; expected a finite positive scale");
  impl_->scale = s;
  impl_->world_min = world.min;
  impl_->offset = {margin_px + 0.5 * (uw - size.x() * s), margin_px + 0.5 * (uh - size.y() * s)};
}

double Canvas::PixelsPerMetre() const { return impl_->scale; }

Eigen::Vector2d Canvas::WorldToPixel(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = impl_->ToGl(p);
  return {g.x(), impl_->height - g.y()};
}

Eigen::Vector2d Canvas::PixelToWorld(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d g(px.x(), impl_->height - px.y());
  return (g - impl_->offset) / impl_->scale + impl_->world_min;
}

void Canvas::Clear(Rgba c) {
  impl_->MakeCurrent();
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas::DrawPolyline(const std::vector<Eigen::Vector2d>& pts, Rgba c, double width_px, bool closed) {
  impl_->MakeCurrent();
  std::vector<Eigen::Vector2d> g;
  g.reserve(pts.size());
  for (const auto& p : pts) g.push_back(impl_->ToGl(p));
  gl::SetColor(c);
  gl::Polyline(g, width_px, closed);
}

void Canvas::DrawLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgba c, double width_px) {
  DrawPolyline({a, b}, c, width_px, false);
}

void Canvas::DrawPoints(const std::vector<Eigen::Vector2d>& pts, Rgba c, double size_px) {
  impl_->MakeCurrent();
  gl::SetColor(c);
  for (const auto& p : pts) gl::Square(impl_->ToGl(p), size_px);
}

void Canvas::DrawPoints(const std::vector<Eigen::Vector2d>& pts, const std::vector<Rgba>& colors, double size_px) {
  if (colors.size() != pts.size())
    throw RenderError("Canvas::DrawPoints: " + std::to_string(pts.size()) + " points but " +
                      std::to_string(colors.size()) + " colours");
  impl_->MakeCurrent();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    gl::SetColor(colors[i]);
    gl::Square(impl_->ToGl(pts[i]), size_px);
  }
}

void Canvas::DrawCircle(const Eigen::Vector2d& center, double radius_m, Rgba c, double width_px) {
  const double r_px = radius_m * impl_->scale;
  const int n = ClampedCeil(2.0 * M_PI * r_px / 3.0, 16, 256);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    pts.push_back(center + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  DrawPolyline(pts, c, width_px, true);
}

void Canvas::FillCircle(const Eigen::Vector2d& center, double radius_m, Rgba c) {
  impl_->MakeCurrent();
  gl::SetColor(c);
  gl::Disc(impl_->ToGl(center), radius_m * impl_->scale);
}

void Canvas::FillPolygon(const std::vector<Eigen::Vector2d>& pts, Rgba c) {
  impl_->MakeCurrent();
  std::vector<Eigen::Vector2d> g;
  for (const auto& p : pts) g.push_back(impl_->ToGl(p));
  gl::SetColor(c);
  gl::Polygon(g);
}

Image Canvas::Read() const {
  impl_->MakeCurrent();
  glFinish();
  Image img;
  img.width = impl_->width;
  img.height = impl_->height;
  img.rgba.resize(impl_->buffer.size());
  const std::size_t row = static_cast<std::size_t>(img.width) * 4;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(impl_->buffer.data() + static_cast<std::size_t>(img.height - 1 - y) * row, row,
                img.rgba.data() + static_cast<std::size_t>(y) * row);
  return img;
}

void Canvas::SavePng(const std::string& path) const { WritePng(Read(), path); }

}  // namespace mwf::render
