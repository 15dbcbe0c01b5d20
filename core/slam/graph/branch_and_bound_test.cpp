#include "core/slam/graph/branch_and_bound.hpp"

#include <gtest/gtest.h>

#include "core/slam/graph/testing/grids.hpp"
#include "core/types/rng.hpp"

namespace mwf::slam::graph {
namespace {

ProbabilityGrid RandomGrid(Rng& rng, int cells, double res) {
  ProbabilityGrid g(res, 0.1, 0.9);
  g.GrowToInclude({0, 0}, {cells * res, cells * res});
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      if (rng.Uniform() < 0.7) g.SetProbability(ix, iy, rng.Uniform(0.1, 0.9));
    }
  }
  return g;
}

TEST(GraphBranchAndBound, PrecomputationIsWindowMaximum) {
  Rng rng(3, "bnb-precomp");
  const ProbabilityGrid g = RandomGrid(rng, 12, 0.1);
  const PrecomputationGridStack stack(g, 4);
  for (int level = 0; level < 4; ++level) {
    const int w = 1 << level;
    for (int iy = -w; iy < g.height() + 1; iy += 3) {
      for (int ix = -w; ix < g.width() + 1; ix += 2) {
        int m = 0;
        for (int y = iy; y < iy + w; ++y) {
          for (int x = ix; x < ix + w; ++x) m = std::max<int>(m, stack.Get(0, x, y));
        }
        ASSERT_EQ(stack.Get(level, ix, iy), m) << level << " " << ix << " " << iy;
      }
    }
  }
}

TEST(GraphBranchAndBound, SameBestPoseAsExhaustiveSearch) {
  for (int trial = 0; trial < 6; ++trial) {
    Rng rng(11 + trial, "bnb-vs-exhaustive");
    const ProbabilityGrid g = RandomGrid(rng, 50, 0.05);
    PointCloud points;
    for (int i = 0; i < 30; ++i) points.push_back({rng.Uniform(-0.8, 0.8), rng.Uniform(-0.8, 0.8)});
    const PrecomputationGridStack stack(g, 1 + trial % 4 + 2);
    const Pose2 initial{1.25 + rng.Uniform(-0.1, 0.1), 1.25 + rng.Uniform(-0.1, 0.1), rng.Uniform(-1, 1)};
    const SearchWindow window{0.4, 0.15};
    const auto exhaustive = ExhaustiveMatch(stack, points, initial, window, 0.0);
    const auto bnb = BranchAndBoundMatch(stack, points, initial, window, 0.0);
    ASSERT_TRUE(exhaustive && bnb);
    EXPECT_EQ(bnb->score, exhaustive->score) << trial;
    EXPECT_EQ(bnb->pose.x, exhaustive->pose.x) << trial;
    EXPECT_EQ(bnb->pose.y, exhaustive->pose.y) << trial;
    EXPECT_EQ(bnb->pose.theta, exhaustive->pose.theta) << trial;
    // A threshold above the best score finds nothing in either.
    EXPECT_FALSE(BranchAndBoundMatch(stack, points, initial, window, exhaustive->score + 0.01));
    EXPECT_FALSE(ExhaustiveMatch(stack, points, initial, window, exhaustive->score + 0.01));
  }
}

TEST(GraphBranchAndBound, FindsLoopClosureOffsetInRoom) {
  const auto walls = testing::IrregularRoom();
  const ProbabilityGrid g = testing::WallGrid(walls, {-0.5, -0.5}, {6.5, 4.5}, 0.05, 0.03);
  const PrecomputationGridStack stack(g, 7);
  const Pose2 truth{2.3, 2.6, 1.0};
  const PointCloud points = testing::ScanPoints(walls, truth, 180, 2 * M_PI);
  const Pose2 initial{truth.x + 1.3, truth.y - 0.9, truth.theta - 0.35};
  const auto m = BranchAndBoundMatch(stack, points, initial, SearchWindow{2.0, 0.5}, 0.5);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->pose.x, truth.x, 0.05);
  EXPECT_NEAR(m->pose.y, truth.y, 0.05);
  EXPECT_NEAR(m->pose.theta, truth.theta, 0.02);
  EXPECT_GT(m->score, 0.6);
}

}  // namespace
}  // namespace mwf::slam::graph
