// A headless drawing canvas in world coordinates (metres, y up), rendered with OpenGL through OSMesa
// (no display needed) into an RGBA buffer. Deterministic: no multisampling or smoothing, all
// geometry converted to pixel coordinates on the CPU in double precision, so the same calls give
// the same pixels. Every drawing call uses this canvas's own GL context, so canvases may coexist
// (one thread at a time).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/render/image.hpp"
#include "core/types/occupancy_grid.hpp"
#include "core/types/pose2.hpp"

namespace mwf::render {

// An axis-aligned box in world coordinates; empty until a point is added.
struct Bounds {
  Eigen::Vector2d min{1e300, 1e300};
  Eigen::Vector2d max{-1e300, -1e300};

  bool Empty() const { return min.x() > max.x() || min.y() > max.y(); }
  void Add(const Eigen::Vector2d& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  void Add(const Bounds& b) { if (!b.Empty()) { Add(b.min); Add(b.max); } }
  // The box grown by margin_m on every side.
  Bounds Padded(double margin_m) const {
    Bounds b = *this;
    b.min.array() -= margin_m;
    b.max.array() += margin_m;
    return b;
  }
  Eigen::Vector2d Size() const { return max - min; }
};

// The world-frame box a grid covers (its cells' outer edges; origin.theta must be 0).
Bounds GridBounds(const OccupancyGrid& grid);

// How grid cells map to colours. Trinary: occupied (p >= occupied_thresh), free (0 <= p <=
// free_thresh), else unknown (p < 0 or in between). Shaded: p in [0,1] blends free → occupied
// linearly, p < 0 is unknown. A colour with alpha 0 leaves those cells undrawn.
struct GridStyle {
  enum class Mode { kTrinary, kShaded };
  Mode mode = Mode::kTrinary;
  Rgba occupied = colors::kBlack;
  Rgba free = colors::kWhite;
  Rgba unknown = colors::kLightGrey;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;

  // Occupied cells only, in `c` (free and unknown transparent): the overlay layers.
  static GridStyle OccupiedOnly(Rgba c) {
    GridStyle s;
    s.occupied = c;
    s.free = colors::kTransparent;
    s.unknown = colors::kTransparent;
    return s;
  }
};

enum class Marker { kDisc, kSquare, kCross, kPlus, kTriangle };

class Canvas {
 public:
  // A width_px × height_px canvas cleared to `background`, with the view set to [0,w]×[0,h]
  // metres until SetView. Throws RenderError (never crashes) when the size is not in
  // [1, OSMesa's maximum] or the OSMesa context cannot be created.
  Canvas(int width_px, int height_px, Rgba background = colors::kWhite);
  // A canvas sized to show `world` at pixels_per_m (each side capped at max_side_px, scale
  // reduced to fit), with margin_px of blank border; the view is set to `world`. Throws RenderError
  // for empty or non-finite bounds and for bounds too small to scale (a denormal-sized box).
  static Canvas ForBounds(const Bounds& world, double pixels_per_m, int max_side_px = 2000,
                          int margin_px = 10, Rgba background = colors::kWhite);
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const;
  int height() const;

  // Maps `world` into the canvas minus margin_px on each side, centred, same scale on both axes
  // (aspect kept), y up. Throws RenderError for an empty or non-finite box, or one whose pixels per
  // metre is not a finite positive number.
  void SetView(const Bounds& world, int margin_px = 10);
  // Pixels per metre of the current view.
  double PixelsPerMetre() const;
  // Pixel position of a world point: x right, y down from the image's top-left corner; the
  // centre of pixel (i, j) is (i + 0.5, j + 0.5).
  Eigen::Vector2d WorldToPixel(const Eigen::Vector2d& p_world) const;
  // Inverse of WorldToPixel.
  Eigen::Vector2d PixelToWorld(const Eigen::Vector2d& p_pixel) const;

  // Clears the whole canvas to `c`.
  void Clear(Rgba c);
  // Draws the grid as one texture (nearest-neighbour texels; when a cell is smaller than a
  // pixel, blocks of cells are pooled keeping occupied over free over unknown, so thin walls
  // never vanish; at most the whole grid becomes one texel, whatever the scale). grid_to_world places
  // the grid frame in the world (e.g. a registration). Throws RenderError for a cell count that does
  // not match width x height or a resolution that is not positive and finite.
  void DrawGrid(const OccupancyGrid& grid, const GridStyle& style = {}, const Pose2& grid_to_world = {});
  // A polyline through `pts` (closed joins last to first), width in pixels, round joins.
  void DrawPolyline(const std::vector<Eigen::Vector2d>& pts, Rgba c, double width_px = 1.0,
                    bool closed = false);
  // One straight segment.
  void DrawLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgba c, double width_px = 1.0);
  // Square dots of size_px centred on each point.
  void DrawPoints(const std::vector<Eigen::Vector2d>& pts, Rgba c, double size_px = 2.0);
  // Same with one colour per point (colors.size() must equal pts.size(); throws otherwise).
  void DrawPoints(const std::vector<Eigen::Vector2d>& pts, const std::vector<Rgba>& colors,
                  double size_px = 2.0);
  // Circle outline of radius_m (world), width in pixels.
  void DrawCircle(const Eigen::Vector2d& center, double radius_m, Rgba c, double width_px = 1.0);
  // Filled disc of radius_m (world).
  void FillCircle(const Eigen::Vector2d& center, double radius_m, Rgba c);
  // Outline of the n_sigma ellipse of a 2×2 covariance (m²) around center.
  void DrawEllipse(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance, double n_sigma,
                   Rgba c, double width_px = 1.0);
  // Fills any simple polygon (convex or concave, either winding) in world coordinates.
  void FillPolygon(const std::vector<Eigen::Vector2d>& pts, Rgba c);
  // A marker of size_px (pixels, independent of zoom) centred on p.
  void DrawMarker(const Eigen::Vector2d& p, Marker shape, double size_px, Rgba c);
  // An arrow from `from` to `to` (world) with a head of head_px pixels.
  void DrawArrow(const Eigen::Vector2d& from, const Eigen::Vector2d& to, Rgba c, double width_px = 1.5,
                 double head_px = 8.0);
  // A pose as an arrow of length_m along its heading, with a dot at its position.
  void DrawPose(const Pose2& pose, double length_m, Rgba c, double width_px = 1.5);
  // A bar of length_m world metres (default 1 m) with end ticks and its length as text ("1 m"),
  // in the bottom-left corner.
  void DrawScaleBar(double length_m = 1.0, Rgba c = colors::kBlack);
  // Legend swatches (filled squares) stacked in the top-right corner, one per colour.
  void DrawLegendSwatches(const std::vector<Rgba>& entries, double swatch_px = 10.0);

  // Text in a 5×7 bitmap font (letters, digits, space and . , : - + = _ / % ( ) #;
  // any other character draws as a filled box), `scale` pixels per font pixel, its top-left corner
  // at top_left_px (image coordinates, rounded to whole pixels).
  void DrawTextPx(const Eigen::Vector2d& top_left_px, const std::string& text, Rgba c, int scale = 1);
  // Same with the top-left corner at a world point moved by offset_px (image coordinates).
  void DrawLabel(const Eigen::Vector2d& p_world, const std::string& text, Rgba c, int scale = 1,
                 const Eigen::Vector2d& offset_px = Eigen::Vector2d(4.0, -10.0));
  // Width in pixels of `text` drawn at `scale`.
  static int TextWidthPx(const std::string& text, int scale = 1);
  // A legend box in the top-right corner: one colour swatch and label per entry.
  void DrawLegend(const std::vector<std::pair<Rgba, std::string>>& entries, int scale = 1);

  // The rendered pixels so far (top row first).
  Image Read() const;
  // Writes Read() as a PNG; throws RenderError naming the path on failure.
  void SavePng(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  explicit Canvas(std::unique_ptr<Impl> impl);
};

// Renders one grid alone (style colours, view = its bounds, at most max_side_px per side).
Image RenderGrid(const OccupancyGrid& grid, const GridStyle& style = {}, int max_side_px = 2000);

}  // namespace mwf::render
