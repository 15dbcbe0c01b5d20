// Tests of the OSMesa canvas: pixel colours at known places, grids as textures, overlays, PNG
// round trip, determinism and clear errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>

#include "bench/render/canvas.hpp"
#include "bench/render/overlay.hpp"
#include "bench/render/scene.hpp"

namespace mwf::render {
namespace {

Bounds Box(double x0, double y0, double x1, double y1) {
  Bounds b;
  b.Add(Eigen::Vector2d(x0, y0));
  b.Add(Eigen::Vector2d(x1, y1));
  return b;
}

// The pixel under a world point.
Rgba PixelAt(const Canvas& c, const Image& img, double x, double y) {
  const Eigen::Vector2d p = c.WorldToPixel({x, y});
  return img.At(static_cast<int>(p.x()), static_cast<int>(p.y()));
}

Image TinyScene() {
  Canvas c(100, 100);
  c.SetView(Box(0, 0, 10, 10), 0);
  c.FillPolygon({{1, 1}, {3, 1}, {3, 3}, {1, 3}}, colors::kRed);
  c.DrawLine({5, 5}, {9, 5}, colors::kBlue, 3.0);
  c.FillCircle({7, 8}, 1.0, colors::kGreen);
  c.DrawScaleBar(1.0);
  return c.Read();
}

TEST(Canvas, TinySceneHasExpectedColoursAtKnownPixels) {
  Canvas c(100, 100);
  c.SetView(Box(0, 0, 10, 10), 0);
  EXPECT_DOUBLE_EQ(c.PixelsPerMetre(), 10.0);
  const Image img = TinyScene();
  // World (2,2) → pixel (20, 80): y up in the world, down in the image.
  EXPECT_EQ(img.At(20, 80), colors::kRed);
  EXPECT_EQ(img.At(50, 20), colors::kWhite);
  EXPECT_EQ(PixelAt(c, img, 7.0, 5.0), colors::kBlue);
  EXPECT_EQ(PixelAt(c, img, 7.0, 5.5), colors::kWhite);  // 3 px wide line = ±0.15 m
  EXPECT_EQ(PixelAt(c, img, 7.0, 8.0), colors::kGreen);
  EXPECT_EQ(PixelAt(c, img, 7.95, 8.95), colors::kWhite);  // outside the unit disc
  EXPECT_EQ(img.At(0, 0).a, 255);
}

TEST(Canvas, ViewKeepsAspectAndCentres) {
  Canvas c(200, 100);
  c.SetView(Box(0, 0, 10, 10), 0);  // 10 px/m, centred horizontally
  EXPECT_DOUBLE_EQ(c.PixelsPerMetre(), 10.0);
  const Eigen::Vector2d p = c.WorldToPixel({0, 0});
  EXPECT_DOUBLE_EQ(p.x(), 50.0);
  EXPECT_DOUBLE_EQ(p.y(), 100.0);
  const Eigen::Vector2d w = c.PixelToWorld({150.0, 0.0});
  EXPECT_NEAR(w.x(), 10.0, 1e-12);
  EXPECT_NEAR(w.y(), 10.0, 1e-12);
}

TEST(Canvas, ConcavePolygonLeavesNotchEmpty) {
  Canvas c(100, 100);
  c.SetView(Box(0, 0, 10, 10), 0);
  // An L: the square [1,9]² minus its top-right quarter [5,9]².
  c.FillPolygon({{1, 1}, {9, 1}, {9, 5}, {5, 5}, {5, 9}, {1, 9}}, colors::kBlack);
  const Image img = c.Read();
  EXPECT_EQ(PixelAt(c, img, 3, 3), colors::kBlack);
  EXPECT_EQ(PixelAt(c, img, 7, 3), colors::kBlack);
  EXPECT_EQ(PixelAt(c, img, 3, 7), colors::kBlack);
  EXPECT_EQ(PixelAt(c, img, 7, 7), colors::kWhite);
}

TEST(Canvas, GridIsDrawnWithTrinaryColours) {
  OccupancyGrid g(1.0, Pose2{0, 0, 0}, 4, 4);
  g.at(1, 2) = 0.9f;  // occupied
  g.at(0, 0) = 0.0f;  // free; the rest unknown
  Canvas c(40, 40, colors::kMagenta);
  c.SetView(GridBounds(g), 0);
  c.DrawGrid(g);
  const Image img = c.Read();
  EXPECT_EQ(PixelAt(c, img, 1.5, 2.5), colors::kBlack);
  EXPECT_EQ(PixelAt(c, img, 0.5, 0.5), colors::kWhite);
  EXPECT_EQ(PixelAt(c, img, 3.5, 3.5), colors::kLightGrey);
  EXPECT_EQ(img.At(15, 15), colors::kBlack);  // cell (1,2) spans pixels x 10..19, y 10..19
}

TEST(Canvas, GridTransformPlacesCells) {
  OccupancyGrid g(1.0, Pose2{0, 0, 0}, 2, 1);
  g.at(1, 0) = 1.0f;  // the cell [1,2]×[0,1]
  Canvas c(40, 40);
  c.SetView(Box(-2, -2, 2, 2), 0);
  c.DrawGrid(g, GridStyle::OccupiedOnly(colors::kBlue), Pose2{0, 0, M_PI / 2});  // → [-1,0]×[1,2]
  const Image img = c.Read();
  EXPECT_EQ(PixelAt(c, img, -0.5, 1.5), colors::kBlue);
  EXPECT_EQ(PixelAt(c, img, 1.5, 0.5), colors::kWhite);
}

TEST(Canvas, ThinWallSurvivesDownscaling) {
  OccupancyGrid g(0.01, Pose2{0, 0, 0}, 1000, 1000);
  for (int ix = 0; ix < 1000; ++ix) g.at(ix, 503) = 1.0f;  // one cell thick, at y = 5.03 m
  Canvas c(100, 100);
  c.SetView(GridBounds(g), 0);
  c.DrawGrid(g, GridStyle::OccupiedOnly(colors::kBlack));
  const Image img = c.Read();
  int black = 0;
  for (int y = 0; y < 100; ++y) black += img.At(50, y) == colors::kBlack;
  EXPECT_EQ(black, 1);
  EXPECT_EQ(PixelAt(c, img, 5.0, 5.035), colors::kBlack);
}

TEST(Overlay, GroundTruthRedEstimateBlue) {
  OccupancyGrid gt(0.1, Pose2{0, 0, 0}, 20, 20), est(0.1, Pose2{0, 0, 0}, 20, 20);
  for (int i = 0; i < 20; ++i) {
    gt.at(i, 5) = 1.0f;    // wall at y = 0.5..0.6 in both
    est.at(i, 5) = 1.0f;
    gt.at(2, i) = 1.0f;    // only in the ground truth
    est.at(15, i) = 1.0f;  // only in the estimate (a ghost)
  }
  OverlayOptions o;
  o.pixels_per_m = 100.0;
  o.margin_px = 0;
  o.scale_bar = false;
  o.padding_m = 0.0;
  o.legend = false;
  const Image img = RenderOverlay(gt, est, {}, o);
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 200);
  auto at = [&](double x, double y) { return img.At(static_cast<int>(x * 100), static_cast<int>(200 - y * 100)); };
  EXPECT_EQ(at(0.25, 1.5), colors::kRed);
  EXPECT_EQ(at(1.55, 1.5), colors::kBlue);
  EXPECT_EQ(at(1.0, 0.55), colors::kBlue);  // estimate drawn over matching ground truth
  EXPECT_EQ(at(1.0, 1.5), colors::kWhite);
}

// The fuzzer's crash: an estimate whose origin is 1e30 (or 1e12) m from the ground truth, or with an
// extreme resolution, made DrawGrid's cells-per-texel overflow an int and index out of the pooled
// buffer. Now every such overlay renders (both maps as specks of a huge view) or throws RenderError.
TEST(Overlay, FarApartMapsAndExtremeResolutionsDoNotCrash) {
  OccupancyGrid gt(0.05, Pose2{0, 0, 0}, 8, 8);
  for (int i = 0; i < 8; ++i) gt.at(i, 0) = 1.0f;
  OverlayOptions o;
  for (const double x : {1e12, 1e30, 1e300, -1e300}) {
    OccupancyGrid est = gt;
    est.origin.x = x;
    const Image img = RenderOverlay(gt, est, {}, o);
    EXPECT_GE(img.width, 1) << x;
    EXPECT_LE(img.width, o.max_side_px + 2 * o.margin_px) << x;
  }
  for (const double res : {1e300, 1e-300, 5e-324}) {
    OccupancyGrid est = gt;
    est.resolution_m = res;
    EXPECT_NO_THROW(RenderOverlay(gt, est, {}, o)) << res;
  }
  // Maps at -1e308 and 1e308: the view's size overflows to inf, a clean error.
  OccupancyGrid a = gt, b = gt;
  a.origin.x = -1e308;
  b.origin.x = 1e308;
  EXPECT_THROW(RenderOverlay(a, b, {}, o), RenderError);
  // A grid alone at a denormal resolution: its view is too small to scale; a clean error too.
  OccupancyGrid speck = gt;
  speck.resolution_m = 5e-324;
  EXPECT_THROW(RenderGrid(speck), RenderError);
}

// DrawGrid pools at most the whole grid into one texel, whatever the scale.
TEST(Canvas, GridFarSmallerThanAPixelIsOneTexel) {
  OccupancyGrid g(1e-4, Pose2{0, 0, 0}, 3, 2);
  for (float& c : g.cells) c = 1.0f;
  Canvas c(50, 50);
  c.SetView(Box(-1e9, -1e9, 1e9, 1e9), 0);
  EXPECT_NO_THROW(c.DrawGrid(g, GridStyle::OccupiedOnly(colors::kBlack)));
  EXPECT_NO_THROW(c.DrawCircle({0, 0}, 1e300, colors::kBlack));
  EXPECT_NO_THROW(c.FillCircle({0, 0}, 1e300, colors::kBlack));
  EXPECT_NO_THROW(c.DrawLabel({1e300, 0}, "far", colors::kBlack));
  EXPECT_NO_THROW(c.Read());
  Bounds inf = Box(0, 0, 1, 1);
  inf.max.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(c.SetView(inf, 0), RenderError);
  EXPECT_THROW(Canvas::ForBounds(inf, 10.0), RenderError);
  g.resolution_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c.DrawGrid(g), RenderError);
}

TEST(Scene, GeometryDrawsWallsSolidsPosts) {
  world::Geometry g;
  world::Wall wall;
  wall.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  wall.closed = true;
  g.walls.push_back(wall);
  world::Solid box;
  box.points = {{2, 2}, {4, 2}, {4, 4}, {2, 4}};
  g.solids.push_back(box);
  world::Post post;
  post.center = {7, 7};
  post.radius_m = 0.3;
  g.posts.push_back(post);
  const Bounds b = GeometryBounds(g);
  EXPECT_DOUBLE_EQ(b.max.x(), 10.0);
  Canvas c(110, 110);
  c.SetView(b, 5);
  DrawGeometry(c, g);
  const Image img = c.Read();
  EXPECT_EQ(PixelAt(c, img, 3, 3), colors::kGrey);
  EXPECT_EQ(PixelAt(c, img, 7, 7), colors::kBlack);
  EXPECT_EQ(PixelAt(c, img, 5, 0.0), colors::kBlack);
  EXPECT_EQ(PixelAt(c, img, 5, 5), colors::kWhite);
}

TEST(Scene, ScanPointsTakeTheirBeamColours) {
  LaserScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = M_PI / 2;
  scan.angle_max = M_PI;
  scan.range_min = 0.1;
  scan.range_max = 10.0;
  scan.ranges = {2.0f, 3.0f, 50.0f};  // +x, +y, no return
  Canvas c(100, 100);
  c.SetView(Box(0, 0, 10, 10), 0);
  DrawScan(c, scan, Pose2{5, 5, 0}, {colors::kRed, colors::kGreen, colors::kBlue}, 3.0);
  const Image img = c.Read();
  EXPECT_EQ(PixelAt(c, img, 7.0, 5.0), colors::kRed);
  EXPECT_EQ(PixelAt(c, img, 5.0, 8.0), colors::kGreen);
  EXPECT_EQ(PixelAt(c, img, 0.0, 5.0), colors::kWhite);
  EXPECT_THROW(DrawScan(c, scan, Pose2{}, std::vector<Rgba>{colors::kRed}), RenderError);
}

TEST(Canvas, TextPixelsFollowTheFont) {
  Canvas c(60, 30);
  c.DrawTextPx({10, 10}, "1", colors::kBlack, 2);  // row 0 of '1' is "..#..": pixels x 14-15
  const Image img = c.Read();
  EXPECT_EQ(img.At(14, 10), colors::kBlack);
  EXPECT_EQ(img.At(15, 11), colors::kBlack);
  EXPECT_EQ(img.At(12, 10), colors::kWhite);
  EXPECT_EQ(img.At(16, 10), colors::kWhite);
  EXPECT_EQ(img.At(12, 22), colors::kBlack);  // bottom row ".###." at y 22-23, x 12-17
  EXPECT_EQ(img.At(17, 23), colors::kBlack);
  EXPECT_EQ(img.At(18, 23), colors::kWhite);
  EXPECT_EQ(Canvas::TextWidthPx("1 m", 2), (3 * 6 - 1) * 2);
  Canvas d(120, 60);
  d.DrawLegend({{colors::kRed, "ground truth"}, {colors::kBlue, "estimate"}});
  d.DrawScaleBar(1.0);
  const Image li = d.Read();
  int red = 0;
  for (int y = 0; y < li.height; ++y)
    for (int x = 0; x < li.width; ++x) red += li.At(x, y) == colors::kRed;
  EXPECT_EQ(red, 7 * 7);  // one 7×7 swatch
}

TEST(Canvas, SameInputGivesSamePngBytes) {
  const auto a = EncodePng(TinyScene());
  const auto b = EncodePng(TinyScene());
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 60u);
}

TEST(Canvas, InterleavedCanvasesKeepTheirPixels) {
  Canvas a(50, 50), b(50, 50);
  a.SetView(Box(0, 0, 5, 5), 0);
  b.SetView(Box(0, 0, 5, 5), 0);
  a.FillPolygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, colors::kRed);
  b.Clear(colors::kBlue);
  a.FillPolygon({{3, 3}, {5, 3}, {5, 5}, {3, 5}}, colors::kGreen);
  const Image ia = a.Read(), ib = b.Read();
  EXPECT_EQ(PixelAt(a, ia, 1, 1), colors::kRed);
  EXPECT_EQ(PixelAt(a, ia, 4, 4), colors::kGreen);
  EXPECT_EQ(PixelAt(a, ia, 4, 1), colors::kWhite);
  EXPECT_EQ(PixelAt(b, ib, 1, 1), colors::kBlue);
}

TEST(Png, WriteReadRoundTrip) {
  const Image img = TinyScene();
  const std::string path = (std::filesystem::temp_directory_path() / "mwf_render_test.png").string();
  WritePng(img, path);
  const Image back = ReadPng(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Png, ErrorsAreClear) {
  EXPECT_THROW(ReadPng("/nonexistent/x.png"), RenderError);
  EXPECT_THROW(WritePng(TinyScene(), "/nonexistent/dir/x.png"), RenderError);
  EXPECT_THROW(Canvas(0, 10), RenderError);
  EXPECT_THROW(Canvas(100000, 10), RenderError);
  Canvas c(10, 10);
  EXPECT_THROW(c.SetView(Bounds{}), RenderError);
  EXPECT_THROW(c.DrawPoints({{0, 0}}, std::vector<Rgba>{}), RenderError);
}

}  // namespace
}  // namespace mwf::render
