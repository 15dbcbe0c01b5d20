// End to end: maps saved in map_server format, read back, evaluated by ADNN and drawn as an overlay
// (what `mwf eval-map` does).
#include <gtest/gtest.h>

#include <filesystem>

#include "bench/eval/adnn.hpp"
#include "bench/eval/geometry_map.hpp"
#include "bench/export/map_io.hpp"
#include "bench/render/overlay.hpp"

namespace mwf::eval {
namespace {

world::Geometry Room(const Pose2& t) {
  world::Geometry g;
  world::Wall w;
  for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 4}, {0, 4}})
    w.points.push_back(t.Transform(p));
  w.closed = true;
  g.walls.push_back(w);
  return g;
}

TEST(EvalMapFiles, SavedMapsGiveTheSameAdnnAndAnOverlay) {
  const auto dir = std::filesystem::temp_directory_path() / "mwf_eval_io_test";
  std::filesystem::create_directories(dir);
  const Pose2 moved{0.4, -0.3, 0.2};
  const OccupancyGrid gt = RasterizeGeometry(Room({}), 0.02);
  OccupancyGrid est = RasterizeGeometry(Room(moved), 0.02);
  exporter::SaveMap(gt, (dir / "gt").string());
  exporter::SaveMap(est, (dir / "est").string());
  const OccupancyGrid gt_back = exporter::LoadMap((dir / "gt.yaml").string());
  const OccupancyGrid est_back = exporter::LoadMap((dir / "est.yaml").string());
  EXPECT_EQ(OccupiedPoints(gt_back), OccupiedPoints(gt));
  const AdnnResult direct = ComputeAdnn(gt, est);
  const AdnnResult files = ComputeAdnn(gt_back, est_back);
  EXPECT_DOUBLE_EQ(files.gt_to_est_m, direct.gt_to_est_m);
  EXPECT_LT(files.gt_to_est_m, 0.01);
  EXPECT_NEAR(WrapAngle(files.est_to_gt.theta + 0.2), 0.0, 0.003);

  render::OverlayOptions o;
  o.est_to_gt = files.est_to_gt;
  o.pixels_per_m = 50.0;  // one pixel per cell
  const render::Image img = render::RenderOverlay(gt_back, est_back, {}, o);
  int red = 0, blue = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      red += img.At(x, y) == render::colors::kRed;
      blue += img.At(x, y) == render::colors::kBlue;
    }
  EXPECT_GT(blue, 500);  // the registered estimate covers the walls
  EXPECT_LT(red, blue);  // ground truth shows only where the estimate misses it
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mwf::eval
