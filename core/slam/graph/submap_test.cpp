#include "core/slam/graph/submap.hpp"

#include <gtest/gtest.h>

namespace mwf::slam::graph {
namespace {

double P(double odds) { return odds / (1 + odds); }

TEST(GraphSubmap, OddsUpdateByHand) {
  ProbabilityGrid g(0.1, 0.1, 0.9);
  const UpdateTable hit = g.ComputeUpdateTable(Odds(0.55)), miss = g.ComputeUpdateTable(Odds(0.49));
  // One ray along +x from the centre of cell 0 to a return in cell 5.
  RangeData d{{0.05, 0.05}, {{0.55, 0.05}}, {}};
  InsertRangeData(d, hit, miss, g);
  const Eigen::Vector2i end = g.CellIndex({0.55, 0.05});
  const Eigen::Vector2i start = g.CellIndex({0.05, 0.05});
  const double tol = 0.8 / 32766;  // one quantisation step
  EXPECT_NEAR(g.Probability(end.x(), end.y()), 0.55, tol);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(g.Probability(start.x() + i, start.y()), 0.49, tol) << i;
  EXPECT_FALSE(g.IsKnown(start.x() + 6, start.y()));
  EXPECT_FALSE(g.IsKnown(start.x(), start.y() + 1));
  // Second insertion multiplies the odds: hit 0.55 → odds² , miss 0.49 → odds².
  InsertRangeData(d, hit, miss, g);
  EXPECT_NEAR(g.Probability(end.x(), end.y()), P(Odds(0.55) * Odds(0.55)), 2 * tol);
  EXPECT_NEAR(g.Probability(start.x() + 2, start.y()), P(Odds(0.49) * Odds(0.49)), 2 * tol);
  // Many hits clamp at max_probability.
  for (int k = 0; k < 100; ++k) InsertRangeData(d, hit, miss, g);
  EXPECT_NEAR(g.Probability(end.x(), end.y()), 0.9, 1e-9);
  EXPECT_NEAR(g.Probability(start.x() + 2, start.y()), 0.1, 1e-3);
}

TEST(GraphSubmap, CellUpdatedOncePerInsertionHitWins) {
  ProbabilityGrid g(0.1, 0.1, 0.9);
  const UpdateTable hit = g.ComputeUpdateTable(Odds(0.55)), miss = g.ComputeUpdateTable(Odds(0.49));
  // Two returns: the first lies on the ray to the second, and the two other returns share one cell.
  RangeData d{{0.05, 0.05}, {{0.35, 0.05}, {0.85, 0.05}, {0.86, 0.06}}, {}};
  InsertRangeData(d, hit, miss, g);
  const Eigen::Vector2i c = g.CellIndex({0.35, 0.05}), e = g.CellIndex({0.85, 0.05});
  EXPECT_NEAR(g.Probability(c.x(), c.y()), 0.55, 1e-4);  // hit, not hit-then-miss
  EXPECT_NEAR(g.Probability(e.x(), e.y()), 0.55, 1e-4);  // two hits in one insertion count once
}

TEST(GraphSubmap, TraverseCellsVisitsContiguousCells) {
  std::vector<Eigen::Vector2i> cells;
  TraverseCells(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(3.5, 1.5), [&](int x, int y) { cells.push_back({x, y}); });
  ASSERT_EQ(cells.front(), Eigen::Vector2i(0, 0));
  ASSERT_EQ(cells.back(), Eigen::Vector2i(3, 1));
  EXPECT_EQ(cells.size(), 5u);
  for (std::size_t i = 1; i < cells.size(); ++i) EXPECT_EQ((cells[i] - cells[i - 1]).cwiseAbs().sum(), 1);
}

TEST(GraphSubmap, GrowKeepsContents) {
  ProbabilityGrid g(0.1, 0.1, 0.9);
  g.GrowToInclude({0, 0}, {0.5, 0.5});
  const Eigen::Vector2i c = g.CellIndex({0.25, 0.25});
  g.SetProbability(c.x(), c.y(), 0.7);
  g.GrowToInclude({-10, -10}, {10, 12});
  const Eigen::Vector2i c2 = g.CellIndex({0.25, 0.25});
  EXPECT_NEAR(g.Probability(c2.x(), c2.y()), 0.7, 1e-4);
  EXPECT_TRUE(g.Contains(g.CellIndex({-10, -10}).x(), g.CellIndex({-10, -10}).y()));
  EXPECT_TRUE(g.Contains(g.CellIndex({10, 12}).x(), g.CellIndex({10, 12}).y()));
}

TEST(GraphSubmap, TwoActiveSubmapsOlderFinishedAtTwiceTheSize) {
  SubmapConfig c;
  c.num_range_data = 3;
  c.resolution_m = 0.1;
  c.coarse_resolution_m = 0.2;
  ActiveSubmaps a(c);
  std::vector<int> finished;
  for (int i = 0; i < 12; ++i) {
    RangeData d{{0.1 * i, 0.0}, {{0.1 * i + 1.0, 0.0}}, {}};
    const ActiveSubmaps::InsertResult r = a.Insert(d);
    if (r.finished >= 0) finished.push_back(r.finished);
    std::vector<int> expected = {0};
    if (i >= 3) expected = {0, 1};
    if (i >= 6) expected = {1, 2};
    if (i >= 9) expected = {2, 3};
    EXPECT_EQ(r.inserted, expected) << i;
  }
  EXPECT_EQ(finished, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(a.all()[0]->num_range_data, 6);
  EXPECT_NEAR(a.all()[1]->local_pose.x, 0.3, 1e-12);  // starts at the origin of its first range data
}

}  // namespace
}  // namespace mwf::slam::graph
