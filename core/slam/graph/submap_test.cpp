#include "core/slam/graph/submap.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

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

// The message of g.GrowToInclude(lo, hi) ("" when it grows).
std::string GrowthErrorOf(ProbabilityGrid& g, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  try {
    g.GrowToInclude(lo, hi);
  } catch (const GridMemoryError& e) {
    return e.what();
  }
  return "";
}

TEST(GraphSubmap, GrowthPastTheBoundsNamesTheKeyAndKeepsTheGrid) {
  ProbabilityGrid g(0.1, 0.1, 0.9, GridLimits{100.0, 1.0});
  g.GrowToInclude({0, 0}, {10, 10});  // 140 × 140 cells with the 2 m margins: 38 KB
  const int w = g.width(), h = g.height();
  const Eigen::Vector2d origin = g.origin();
  // A far point (an odometry jump, a wrong mount), past the 100 m extent; no int overflow at 1e9 m.
  for (const double far : {150.0, 1e9, 1e300}) {
    EXPECT_NE(GrowthErrorOf(g, {0, 0}, {far, 0}).find("beyond submaps.max_extent_m = 100 m"), std::string::npos) << far;
    EXPECT_NE(GrowthErrorOf(g, {-far, -far}, {0, 0}).find("submaps.max_extent_m"), std::string::npos) << far;
  }
  // 90 m square at 0.1 m: within the extent, but 941² cells = 1.7 MB, past the 1 MB bound.
  EXPECT_NE(GrowthErrorOf(g, {-40, -40}, {50, 50}).find("beyond submaps.max_grid_memory_mb = 1 MB"), std::string::npos)
      << GrowthErrorOf(g, {-40, -40}, {50, 50});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(GrowthErrorOf(g, {nan, 0}, {1, 1}).find("non-finite"), std::string::npos);
  EXPECT_EQ(g.width(), w);
  EXPECT_EQ(g.height(), h);
  EXPECT_EQ(g.origin(), origin);
  EXPECT_EQ(GrowthErrorOf(g, {-20, -20}, {30, 30}), "");  // 540² cells: 0.56 MB
  // Cell indices of far or non-finite points are clamped: outside the grid, never an overflow.
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1e300, 0), Eigen::Vector2d(-1e300, 1e12), Eigen::Vector2d(nan, nan)}) {
    const Eigen::Vector2i c = g.CellIndex(p);
    EXPECT_FALSE(g.Contains(c.x(), c.y()));
    EXPECT_LE(std::abs(c.x()), ProbabilityGrid::kMaxCellIndex);
    EXPECT_EQ(g.Probability(c.x(), c.y()), 0.1);
  }
}

TEST(GraphSubmap, SubmapGridsTakeTheConfiguredBounds) {
  SubmapConfig c;
  c.max_extent_m = 50.0;
  ActiveSubmaps a(c);
  // A return 80 m away (a mount or range far off): a clear error naming the key, not a 6 GB grid.
  RangeData d{{0, 0}, {{80, 0}}, {}};
  try {
    a.Insert(d);
    ADD_FAILURE() << "expected GridMemoryError";
  } catch (const GridMemoryError& e) {
    EXPECT_NE(std::string(e.what()).find("submaps.max_extent_m = 50"), std::string::npos) << e.what();
  }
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
