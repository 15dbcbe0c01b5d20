// Canvas: an occupancy grid drawn as texture(s) — one texture unless the grid exceeds the GL
// texture size limit, in which case it is split into tiles of at most that size.
#include <algorithm>
#include <cmath>
#include <string>

#include "bench/render/canvas.hpp"
#include "bench/render/canvas_impl.hpp"

namespace mwf::render {
namespace {

// Pooled cell class: 0 unknown, 1 free, 2 occupied (trinary), with the max probability seen.
struct Pooled {
  int cls = 0;
  float p = -1.0f;
};

int Classify(float p, const GridStyle& s) {
  if (p >= static_cast<float>(s.occupied_thresh)) return 2;
  if (p >= 0.0f && p <= static_cast<float>(s.free_thresh)) return 1;
  return 0;
}

Rgba Blend(Rgba a, Rgba b, double t) {
  auto mix = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (static_cast<double>(y) - x) * t));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

Rgba TexelColor(const Pooled& c, const GridStyle& s) {
  if (s.mode == GridStyle::Mode::kShaded) {
    if (c.p < 0.0f) return s.unknown;
    return Blend(s.free, s.occupied, std::clamp(static_cast<double>(c.p), 0.0, 1.0));
  }
  return c.cls == 2 ? s.occupied : c.cls == 1 ? s.free : s.unknown;
}

}  // namespace

void Canvas::DrawGrid(const OccupancyGrid& grid, const GridStyle& style, const Pose2& grid_to_world) {
  if (grid.width <= 0 || grid.height <= 0) return;
  if (grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height)
    throw RenderError("Canvas::DrawGrid: grid has " + std::to_string(grid.cells.size()) + " cells, expected " +
                      std::to_string(grid.width) + "x" + std::to_string(grid.height));
  impl_->MakeCurrent();
  if (!(grid.resolution_m > 0.0) || !std::isfinite(grid.resolution_m))
    throw RenderError("Canvas::DrawGrid: grid resolution " + std::to_string(grid.resolution_m) +
                      " m is not a positive finite number");
  // Cells per texel: pool blocks when a cell is smaller than a pixel. Computed in double and capped
  // at the grid's larger side (one texel for the whole grid), so a cell far smaller than a pixel
  // (a tiny resolution, or a view spanning far-apart maps) cannot overflow the int.
  const double cell_px = grid.resolution_m * impl_->scale;
  const int max_k = std::max(grid.width, grid.height);
  const double k_wanted = cell_px >= 1.0 ? 1.0 : std::ceil(1.0 / cell_px - 1e-9);
  const int k = k_wanted < max_k ? std::max(1, static_cast<int>(k_wanted)) : max_k;  // NaN, inf → max_k
  const int tw = (grid.width + k - 1) / k, th = (grid.height + k - 1) / k;
  std::vector<Pooled> pooled(static_cast<std::size_t>(tw) * th);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const float p = grid.at(ix, iy);
      Pooled& t = pooled[static_cast<std::size_t>(iy / k) * tw + ix / k];
      t.cls = std::max(t.cls, Classify(p, style));
      t.p = std::max(t.p, p);
    }
  }
  GLint max_tex = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
  const int tile = std::max(64, static_cast<int>(max_tex));
  const Pose2 cell_frame = grid_to_world * grid.origin;  // grid frame (cell (0,0) corner) in world
  const double texel_m = k * grid.resolution_m;
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glEnable(GL_TEXTURE_2D);
  std::vector<std::uint8_t> texels;
  for (int ty0 = 0; ty0 < th; ty0 += tile) {
    for (int tx0 = 0; tx0 < tw; tx0 += tile) {
      const int w = std::min(tile, tw - tx0), h = std::min(tile, th - ty0);
      texels.resize(static_cast<std::size_t>(w) * h * 4);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const Rgba c = TexelColor(pooled[static_cast<std::size_t>(ty0 + y) * tw + tx0 + x], style);
          std::uint8_t* o = texels.data() + (static_cast<std::size_t>(y) * w + x) * 4;
          o[0] = c.r;
          o[1] = c.g;
          o[2] = c.b;
          o[3] = c.a;
        }
      }
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
      // Tile corners in the grid frame → world → GL pixels; texture row 0 is the bottom row.
      const double x0 = tx0 * texel_m, y0 = ty0 * texel_m, x1 = (tx0 + w) * texel_m, y1 = (ty0 + h) * texel_m;
      const Eigen::Vector2d corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      glColor4ub(255, 255, 255, 255);
      glBegin(GL_TRIANGLE_FAN);
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector2d g = impl_->ToGl(cell_frame.Transform(corners[i]));
        glTexCoord2d(uv[i][0], uv[i][1]);
        glVertex2d(g.x(), g.y());
      }
      glEnd();
    }
  }
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
}

Image RenderGrid(const OccupancyGrid& grid, const GridStyle& style, int max_side_px) {
  const Bounds b = GridBounds(grid);
  Canvas canvas = Canvas::ForBounds(b, 1.0 / grid.resolution_m, max_side_px, 0, style.unknown.a ? style.unknown : colors::kWhite);
  canvas.DrawGrid(grid, style);
  return canvas.Read();
}

}  // namespace mwf::render
