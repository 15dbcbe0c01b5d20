#include "core/slam/graph/scan_matching.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/slam/graph/testing/grids.hpp"

namespace mwf::slam::graph {
namespace {

using testing::IrregularRoom;
using testing::ScanPoints;
using testing::WallGrid;

TEST(GraphScanMatching, ScoreIsMeanProbability) {
  ProbabilityGrid g(0.1, 0.1, 0.9);
  g.GrowToInclude({0, 0}, {1, 1});
  const Eigen::Vector2i a = g.CellIndex({0.25, 0.25}), b = g.CellIndex({0.55, 0.25});
  g.SetProbability(a.x(), a.y(), 0.9);
  g.SetProbability(b.x(), b.y(), 0.3);
  // Third point in an unknown cell counts as min probability 0.1.
  EXPECT_NEAR(ScoreMatch(g, {{0.25, 0.25}, {0.55, 0.25}, {0.85, 0.85}}, Pose2{}), (0.9 + 0.3 + 0.1) / 3, 1e-4);
}

TEST(GraphScanMatching, CeresRecoversSmallOffset) {
  const auto walls = IrregularRoom();
  const ProbabilityGrid grid = WallGrid(walls, {-0.5, -0.5}, {6.5, 4.5}, 0.05, 0.05);
  const Pose2 truth{2.2, 1.9, 0.3};
  const PointCloud points = ScanPoints(walls, truth, 180, 2 * M_PI);
  CeresMatcherConfig c;
  c.translation_weight = 0.0;
  c.rotation_weight = 0.0;
  c.max_num_iterations = 50;
  const Pose2 initial{truth.x + 0.04, truth.y - 0.03, truth.theta + 0.02};
  const Pose2 r = CeresMatch(grid, points, initial, initial, c);
  EXPECT_NEAR(r.x, truth.x, 0.005);
  EXPECT_NEAR(r.y, truth.y, 0.005);
  EXPECT_NEAR(r.theta, truth.theta, 0.002);
  EXPECT_GT(ScoreMatch(grid, points, r), ScoreMatch(grid, points, initial));
}

TEST(GraphScanMatching, CeresRegularisationHoldsTarget) {
  const auto walls = IrregularRoom();
  const ProbabilityGrid grid = WallGrid(walls, {-0.5, -0.5}, {6.5, 4.5}, 0.05, 0.05);
  const Pose2 truth{2.2, 1.9, 0.3};
  const PointCloud points = ScanPoints(walls, truth, 180, 2 * M_PI);
  CeresMatcherConfig c;
  c.translation_weight = 1e4;
  c.rotation_weight = 1e4;
  const Pose2 target{truth.x + 0.04, truth.y - 0.03, truth.theta + 0.02};
  const Pose2 r = CeresMatch(grid, points, target, target, c);
  EXPECT_NEAR(r.x, target.x, 1e-3);
  EXPECT_NEAR(r.theta, target.theta, 1e-3);
}

TEST(GraphScanMatching, RealTimeCorrelativeRecoversLargerOffset) {
  const auto walls = IrregularRoom();
  const ProbabilityGrid grid = WallGrid(walls, {-0.5, -0.5}, {6.5, 4.5}, 0.05, 0.03);
  const Pose2 truth{2.0, 2.5, -0.4};
  const PointCloud points = ScanPoints(walls, truth, 180, 2 * M_PI);
  RealTimeMatcherConfig c;
  c.linear_search_window_m = 0.3;
  c.angular_search_window_rad = 0.15;
  c.translation_delta_cost_weight = 0.1;
  c.rotation_delta_cost_weight = 0.1;
  const Pose2 prediction{truth.x - 0.15, truth.y + 0.1, truth.theta - 0.08};
  const MatchResult m = RealTimeCorrelativeMatch(grid, points, prediction, c);
  EXPECT_NEAR(m.pose.x, truth.x, 0.026);  // within half a cell
  EXPECT_NEAR(m.pose.y, truth.y, 0.026);
  EXPECT_NEAR(m.pose.theta, truth.theta, AngularSearchStep(points, 0.05));
  // Ceres finishes the job from there.
  CeresMatcherConfig cc;
  cc.translation_weight = 0.0;
  cc.rotation_weight = 0.0;
  const Pose2 r = CeresMatch(grid, points, m.pose, m.pose, cc);
  EXPECT_NEAR(r.x, truth.x, 0.005);
  EXPECT_NEAR(r.y, truth.y, 0.005);
  EXPECT_NEAR(r.theta, truth.theta, 0.002);
}

TEST(GraphScanMatching, FarOrNonFinitePoseReadsNoCellOutsideTheGrid) {
  // An odometry jump puts the prediction far from the submap: every matcher must read only cells
  // inside the grid (no int overflow of a cell index) and return a finite pose or the initial one.
  const auto walls = IrregularRoom();
  const ProbabilityGrid grid = WallGrid(walls, {-0.5, -0.5}, {6.5, 4.5}, 0.05, 0.05);
  const PointCloud points = ScanPoints(walls, Pose2{2.2, 1.9, 0.3}, 180, 2 * M_PI);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Pose2& far : {Pose2{1e9, 0, 0}, Pose2{-3e6, 2e10, 1.0}, Pose2{1e300, -1e300, 0}, Pose2{nan, 0, 0}}) {
    EXPECT_NEAR(ScoreMatch(grid, points, far), 0.1, 1e-9);  // every point in an unknown cell
    const Pose2 r = CeresMatch(grid, points, far, far, CeresMatcherConfig{});
    EXPECT_TRUE((std::isfinite(r.x) && std::isfinite(r.y)) || (std::isnan(far.x) && std::isnan(r.x)));
    const MatchResult m = RealTimeCorrelativeMatch(grid, points, far, RealTimeMatcherConfig{});
    EXPECT_LE(m.score, 0.1 + 1e-6);
  }
  // Near the border the cost is unchanged: a match just outside still pulls the pose in.
  CeresMatcherConfig c;
  c.translation_weight = 0.0;
  c.rotation_weight = 0.0;
  const Pose2 initial{2.2 + 0.04, 1.9 - 0.03, 0.3};
  const Pose2 r = CeresMatch(grid, points, initial, initial, c);
  EXPECT_NEAR(r.x, 2.2, 0.01);
}

TEST(GraphScanMatching, AngularStepFromFarthestPoint) {
  // acos(1 - r²/(2d²)) ≈ r/d for small r/d.
  EXPECT_NEAR(AngularSearchStep({{10.0, 0.0}, {1.0, 0.0}}, 0.05), 0.005, 1e-5);
}

}  // namespace
}  // namespace mwf::slam::graph
