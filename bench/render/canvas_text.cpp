// Canvas: bitmap text (font5x7), labels and legends.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/render/canvas.hpp"
#include "bench/render/canvas_impl.hpp"
#include "bench/render/font5x7.hpp"

namespace mwf::render {

int Canvas::TextWidthPx(const std::string& text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * font::kAdvance - 1) * std::max(1, scale);
}

void Canvas::DrawTextPx(const Eigen::Vector2d& top_left_px, const std::string& text, Rgba c, int scale) {
  impl_->MakeCurrent();
  gl::SetColor(c);
  const int s = std::max(1, scale);
  // Clamped first: a label of a far-away point must not overflow the rounding or the offsets below.
  if (!std::isfinite(top_left_px.x()) || !std::isfinite(top_left_px.y())) return;
  const long x0 = std::lround(std::clamp(top_left_px.x(), -1e9, 1e9));
  const long y0 = std::lround(std::clamp(top_left_px.y(), -1e9, 1e9));
  static constexpr std::array<std::uint8_t, font::kHeight> kBox{0x1f, 0x1f, 0x1f, 0x1f, 0x1f, 0x1f, 0x1f};
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto* g = font::Glyph(text[i]);
    const auto& rows = g ? *g : kBox;
    for (int r = 0; r < font::kHeight; ++r) {
      for (int col = 0; col < font::kWidth; ++col) {
        if (!(rows[static_cast<std::size_t>(r)] & (1u << (font::kWidth - 1 - col)))) continue;
        // Image pixel (px, py) top-left → GL rows counted from the bottom.
        const double px = static_cast<double>(x0 + (static_cast<long>(i) * font::kAdvance + col) * s);
        const double py = static_cast<double>(y0 + r * s);
        const double gy_top = impl_->height - py, gy_bottom = gy_top - s;
        glVertex2d(px, gy_bottom);
        glVertex2d(px + s, gy_bottom);
        glVertex2d(px + s, gy_top);
        glVertex2d(px, gy_top);
      }
    }
  }
  glEnd();
}

void Canvas::DrawLabel(const Eigen::Vector2d& p_world, const std::string& text, Rgba c, int scale,
                       const Eigen::Vector2d& offset_px) {
  DrawTextPx(WorldToPixel(p_world) + offset_px, text, c, scale);
}

void Canvas::DrawLegend(const std::vector<std::pair<Rgba, std::string>>& entries, int scale) {
  if (entries.empty()) return;
  const int s = std::max(1, scale);
  const int line = (font::kHeight + 4) * s, swatch = font::kHeight * s;
  int text_w = 0;
  for (const auto& e : entries) text_w = std::max(text_w, TextWidthPx(e.second, s));
  const int box_w = 3 * s + swatch + 3 * s + text_w + 3 * s;
  const int box_h = static_cast<int>(entries.size()) * line + 2 * s;
  const double left = impl_->width - 6.0 - box_w, top = 6.0;
  impl_->MakeCurrent();
  // White box with a black border, in GL coordinates.
  const double gl_top = impl_->height - top, gl_bottom = gl_top - box_h;
  gl::SetColor(colors::kBlack);
  gl::Polygon({{left - 1, gl_bottom - 1}, {left + box_w + 1, gl_bottom - 1}, {left + box_w + 1, gl_top + 1}, {left - 1, gl_top + 1}});
  gl::SetColor(colors::kWhite);
  gl::Polygon({{left, gl_bottom}, {left + box_w, gl_bottom}, {left + box_w, gl_top}, {left, gl_top}});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double row_top = top + 2 * s + static_cast<double>(i) * line;
    const double sx = left + 3 * s, sy = impl_->height - row_top;
    gl::SetColor(entries[i].first);
    gl::Polygon({{sx, sy - swatch}, {sx + swatch, sy - swatch}, {sx + swatch, sy}, {sx, sy}});
    DrawTextPx({sx + swatch + 3 * s, row_top}, entries[i].second, colors::kBlack, s);
  }
}

}  // namespace mwf::render
