#include "core/slam/grid/tiled_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <thread>
#include <vector>

namespace mwf::slam::grid {
namespace {

GridConfig Config(double res = 0.1) {
  GridConfig c;
  c.resolution_m = res;
  return c;
}

// Config() with a memory bound of `tiles` tiles.
GridConfig ConfigWithRoomFor(double tiles) {
  GridConfig c = Config();
  c.max_memory_mb = tiles * TileBudget::kTileBytes / 1048576.0;
  return c;
}

TEST(LogOddsGrid, UnknownEverywhereWhenEmpty) {
  LogOddsGrid g(Config());
  EXPECT_EQ(g.LogOdds(0, 0), 0.0f);
  EXPECT_EQ(g.LogOdds(-100000, 100000), 0.0f);
  EXPECT_EQ(g.TileCount(), 0u);
  EXPECT_EQ(g.ToOccupancyGrid().width, 0);
}

TEST(LogOddsGrid, CellOfFloorsNegativeCoordinates) {
  LogOddsGrid g(Config(0.1));
  EXPECT_EQ(g.CellOf({0.05, 0.15}), Eigen::Vector2i(0, 1));
  EXPECT_EQ(g.CellOf({-0.05, -0.15}), Eigen::Vector2i(-1, -2));
  EXPECT_NEAR(g.CellCenter({-1, 2}).x(), -0.05, 1e-12);
  EXPECT_NEAR(g.CellCenter({-1, 2}).y(), 0.25, 1e-12);
}

TEST(LogOddsGrid, GrowsInEveryDirectionAndKeepsValues) {
  LogOddsGrid g(Config());
  g.Add(3, 4, 1.0f);
  EXPECT_EQ(g.TileCount(), 1u);
  g.Add(-500, 7, 0.5f);   // grows left across several tiles
  g.Add(10, -900, -0.5f); // grows down
  g.Add(700, 800, 2.0f);  // grows up-right
  EXPECT_EQ(g.TileCount(), 4u);
  EXPECT_FLOAT_EQ(g.LogOdds(3, 4), 1.0f);
  EXPECT_FLOAT_EQ(g.LogOdds(-500, 7), 0.5f);
  EXPECT_FLOAT_EQ(g.LogOdds(10, -900), -0.5f);
  EXPECT_FLOAT_EQ(g.LogOdds(700, 800), 2.0f);
  EXPECT_EQ(g.LogOdds(4, 4), 0.0f);
  Eigen::Vector2i lo, hi;
  g.Bounds(lo, hi);
  EXPECT_LE(lo.x(), -500);
  EXPECT_LE(lo.y(), -900);
  EXPECT_GT(hi.x(), 700);
  EXPECT_GT(hi.y(), 800);
}

TEST(LogOddsGrid, ClampsLogOdds) {
  GridConfig c = Config();
  c.clamp_logodds = 2.0f;
  LogOddsGrid g(c);
  for (int i = 0; i < 10; ++i) g.Add(0, 0, 1.0f);
  EXPECT_FLOAT_EQ(g.LogOdds(0, 0), 2.0f);
}

TEST(LogOddsGrid, CopyOnWriteNeverLeaksBetweenCopies) {
  LogOddsGrid a(Config());
  for (int i = 0; i < 200; i += 10) a.Add(i, i, 1.0f);  // several tiles on the diagonal
  const std::size_t tiles = a.TileCount();
  ASSERT_GE(tiles, 3u);
  LogOddsGrid b = a;
  EXPECT_EQ(b.SharedTileCount(a), tiles);
  EXPECT_EQ(a.budget().live_tiles(), tiles);  // shared tiles counted once
  b.Add(0, 0, 1.0f);                          // write through one copy
  EXPECT_FLOAT_EQ(b.LogOdds(0, 0), 2.0f);
  EXPECT_FLOAT_EQ(a.LogOdds(0, 0), 1.0f);      // the other is unchanged
  EXPECT_EQ(b.SharedTileCount(a), tiles - 1);  // only the written tile was cloned
  EXPECT_EQ(a.budget().live_tiles(), tiles + 1);
  a.Add(190, 190, -3.0f);
  EXPECT_FLOAT_EQ(b.LogOdds(190, 190), 1.0f);
  EXPECT_EQ(b.SharedTileCount(a), tiles - 2);
  // A write into a new tile of one copy does not appear in the other.
  b.Add(5000, 5000, 1.0f);
  EXPECT_EQ(a.LogOdds(5000, 5000), 0.0f);
}

TEST(LogOddsGrid, ReleasingCopiesReturnsTilesToTheBudget) {
  LogOddsGrid a(Config());
  a.Add(0, 0, 1.0f);
  {
    LogOddsGrid b = a;
    b.Add(0, 0, 1.0f);
    EXPECT_EQ(a.budget().live_tiles(), 2u);
  }
  EXPECT_EQ(a.budget().live_tiles(), 1u);
}

TEST(LogOddsGrid, RayMarksFreeCellsAndHitEnd) {
  LogOddsGrid g(Config());
  g.InsertRay({0, 0}, {10, 3}, true);
  EXPECT_FLOAT_EQ(g.LogOdds(0, 0), g.config().miss_logodds);
  EXPECT_FLOAT_EQ(g.LogOdds(10, 3), g.config().hit_logodds);
  int free_cells = 0;
  for (int y = -1; y <= 4; ++y)
    for (int x = -1; x <= 11; ++x)
      if (g.LogOdds(x, y) < 0.0f) ++free_cells;
  EXPECT_EQ(free_cells, 10);  // Bresenham: max(|dx|, |dy|) cells before the end
  g.InsertRay({0, 0}, {-7, -7}, false);
  EXPECT_FLOAT_EQ(g.LogOdds(-7, -7), g.config().miss_logodds);
  EXPECT_FLOAT_EQ(g.LogOdds(-3, -3), g.config().miss_logodds);
  EXPECT_FLOAT_EQ(g.LogOdds(0, 0), 2 * g.config().miss_logodds);
}

// Cells of the line from `a` to `b` before `b`, by the textbook symmetric Bresenham walk that stops
// when it reaches `b`: the reference for InsertRay's tile-local walk.
std::vector<Eigen::Vector2i> ReferenceLine(Eigen::Vector2i a, const Eigen::Vector2i& b) {
  std::vector<Eigen::Vector2i> cells;
  const int dx = std::abs(b.x() - a.x()), dy = -std::abs(b.y() - a.y());
  const int sx = a.x() < b.x() ? 1 : -1, sy = a.y() < b.y() ? 1 : -1;
  int err = dx + dy;
  while (a != b) {
    cells.push_back(a);
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, a.x() += sx;
    if (e2 <= dx) err += dx, a.y() += sy;
  }
  return cells;
}

TEST(LogOddsGrid, RaysWriteTheCellsOfTheReferenceLineInEveryOctant) {
  // 800 rays from around the origin, up to 300 cells long (so across several 64-cell tiles and into
  // negative coordinates), half ending in a hit, crossing each other so the clamp and the occupancy
  // bits (cleared by later misses) are exercised too; then 400 shallow ones along x and along y.
  GridConfig c = Config();
  c.clamp_logodds = 1.0f;
  LogOddsGrid rays(c), reference(c);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> start(-70, 70), length(-300, 300);
  Eigen::Vector2i lo(0, 0), hi(0, 0);
  for (int k = 0; k < 800; ++k) {
    const Eigen::Vector2i a(start(rng), start(rng));
    const Eigen::Vector2i b = (k % 50 == 0) ? a : Eigen::Vector2i(a.x() + length(rng), a.y() + length(rng));
    const bool hit = k % 2 == 0;
    rays.InsertRay(a, b, hit);
    for (const Eigen::Vector2i& cell : ReferenceLine(a, b)) reference.Add(cell.x(), cell.y(), c.miss_logodds);
    reference.Add(b.x(), b.y(), hit ? c.hit_logodds : c.miss_logodds);
    lo = lo.cwiseMin(a.cwiseMin(b)), hi = hi.cwiseMax(a.cwiseMax(b));
  }
  // 400 shallow rays (|dx| ≥ 3·|dy|, a tenth of them along a row), which walk row by row.
  std::mt19937 shallow_rng(8);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2i a(start(shallow_rng), start(shallow_rng));
    const int dx = length(shallow_rng), dy = k % 10 == 0 ? 0 : length(shallow_rng) / 3;
    const int minor = dy * std::abs(dx) / 300;  // |minor| ≤ |dx| / 3
    const Eigen::Vector2i b =
        k % 2 == 0 ? Eigen::Vector2i(a.x() + dx, a.y() + minor) : Eigen::Vector2i(a.x() + minor, a.y() + dx);
    const bool hit = k % 3 == 0;
    rays.InsertRay(a, b, hit);
    for (const Eigen::Vector2i& cell : ReferenceLine(a, b)) reference.Add(cell.x(), cell.y(), c.miss_logodds);
    reference.Add(b.x(), b.y(), hit ? c.hit_logodds : c.miss_logodds);
    lo = lo.cwiseMin(a.cwiseMin(b)), hi = hi.cwiseMax(a.cwiseMax(b));
  }
  int mismatches = 0, occupied = 0;
  for (int y = lo.y() - 1; y <= hi.y() + 1; ++y)
    for (int x = lo.x() - 1; x <= hi.x() + 1; ++x) {
      mismatches += rays.LogOdds(x, y) != reference.LogOdds(x, y);
      mismatches += rays.OccupiedBits(x, y, 1) != reference.OccupiedBits(x, y, 1);
      occupied += reference.OccupiedBits(x, y, 1) != 0;
    }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(occupied, 100);  // the comparison covers occupied cells, not only free ones
}

TEST(LogOddsGrid, RayAcrossSharedTilesClonesOnlyTouchedTiles) {
  LogOddsGrid a(Config());
  a.InsertRay({0, 0}, {300, 0}, true);  // 5 tiles long
  LogOddsGrid b = a;
  b.InsertRay({0, 5}, {100, 5}, true);  // touches 2 tiles
  EXPECT_EQ(b.SharedTileCount(a), a.TileCount() - 2);
  EXPECT_EQ(a.LogOdds(50, 5), 0.0f);
  EXPECT_LT(b.LogOdds(50, 5), 0.0f);
}

// Rays that a set of grids sharing tiles writes, each grid from its own thread in a concurrent-write
// phase: every grid ends with the cells of writing it alone, the other grids never see its writes,
// and the budget's live and peak tiles do not depend on the interleaving.
TEST(LogOddsGrid, ConcurrentWritesToSharedTilesMatchSerialWrites) {
  LogOddsGrid base(Config(0.05));
  for (int i = 0; i < 400; i += 7) base.InsertRay({0, 0}, {i, 400 - i}, true);  // many shared tiles
  auto write = [](LogOddsGrid& g, int k) {
    for (int i = 0; i < 500; i += 3) g.InsertRay({k, -k}, {i - 250, 300 + k * 20}, (i + k) % 2 == 0);
  };
  // Reference: each copy written alone, one after another, outside a phase.
  std::vector<LogOddsGrid> serial(4, base);
  for (int k = 0; k < 4; ++k) write(serial[static_cast<std::size_t>(k)], k);
  for (int round = 0; round < 3; ++round) {
    LogOddsGrid start(Config(0.05));
    for (int i = 0; i < 400; i += 7) start.InsertRay({0, 0}, {i, 400 - i}, true);
    std::vector<LogOddsGrid> grids(4, start);
    grids.push_back(start);  // a fifth copy that is not written
    const std::size_t live_before = start.budget().live_tiles();
    start.budget().BeginPhase();
    for (LogOddsGrid& g : grids) g.BeginConcurrentWrites();
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) threads.emplace_back(write, std::ref(grids[static_cast<std::size_t>(k)]), k);
    for (std::thread& t : threads) t.join();
    for (LogOddsGrid& g : grids) g.EndConcurrentWrites();
    start.budget().EndPhase();
    for (int k = 0; k < 4; ++k) {
      const OccupancyGrid a = grids[static_cast<std::size_t>(k)].ToOccupancyGrid();
      const OccupancyGrid b = serial[static_cast<std::size_t>(k)].ToOccupancyGrid();
      ASSERT_EQ(a.width, b.width);
      ASSERT_EQ(a.height, b.height);
      EXPECT_TRUE(a.cells == b.cells) << "grid " << k << ", round " << round;
    }
    EXPECT_TRUE(grids[4].ToOccupancyGrid().cells == start.ToOccupancyGrid().cells);
    EXPECT_EQ(grids[4].SharedTileCount(start), start.TileCount());
    // Every written shared tile was cloned by each writer; the originals stay with the unwritten copies.
    std::size_t cloned = 0;
    for (int k = 0; k < 4; ++k) cloned += grids[static_cast<std::size_t>(k)].TileCount() -
                                         grids[static_cast<std::size_t>(k)].SharedTileCount(start);
    EXPECT_EQ(start.budget().live_tiles(), live_before + cloned);
    EXPECT_EQ(start.budget().peak_tiles(), live_before + cloned);
  }
}

// Inside a phase the bound counts every tile acquired since its start, so it holds however the
// threads interleave, and the error names the key.
TEST(LogOddsGrid, MemoryBoundHoldsInAConcurrentPhase) {
  LogOddsGrid a(ConfigWithRoomFor(4.5));
  a.Add(0, 0, 1.0f);
  a.Add(64, 0, 1.0f);
  LogOddsGrid b = a;  // 2 live tiles, both shared
  a.budget().BeginPhase();
  a.BeginConcurrentWrites();
  b.BeginConcurrentWrites();
  a.Add(0, 0, 1.0f);
  a.Add(64, 0, 1.0f);  // a clones both: 4 tiles
  try {
    b.Add(0, 0, 1.0f);
    ADD_FAILURE() << "expected MapMemoryError";
  } catch (const MapMemoryError& e) {
    EXPECT_NE(std::string(e.what()).find("max_memory_mb"), std::string::npos) << e.what();
  }
  a.EndConcurrentWrites();
  b.EndConcurrentWrites();
  a.budget().EndPhase();
  EXPECT_EQ(a.budget().peak_tiles(), 4u);
  EXPECT_FLOAT_EQ(b.LogOdds(0, 0), 1.0f);
}

TEST(LogOddsGrid, MemoryBoundGivesClearError) {
  LogOddsGrid g(ConfigWithRoomFor(3.5));
  g.Add(0, 0, 1.0f);
  g.Add(64, 0, 1.0f);
  g.Add(128, 0, 1.0f);
  try {
    g.Add(192, 0, 1.0f);
    FAIL() << "expected MapMemoryError";
  } catch (const MapMemoryError& e) {
    EXPECT_NE(std::string(e.what()).find("max_memory_mb"), std::string::npos) << e.what();
  }
  EXPECT_EQ(g.budget().live_tiles(), 3u);
  EXPECT_FLOAT_EQ(g.LogOdds(0, 0), 1.0f);  // the grid stays usable
}

TEST(LogOddsGrid, ExtentBoundGivesClearError) {
  GridConfig c = Config(0.1);
  c.max_extent_m = 100.0;
  LogOddsGrid g(c);
  g.Add(0, 0, 1.0f);
  EXPECT_THROW(g.Add(100000, 0, 1.0f), MapMemoryError);
  EXPECT_THROW(g.InsertRay({0, 0}, {0, -2000}, true), MapMemoryError);
}

// The occupancy bits are the log-odds test (> occupied_logodds) for every cell after rays, direct
// writes and copy-on-write clones, including rows that cross tile borders.
TEST(LogOddsGrid, OccupancyBitsMirrorLogOdds) {
  GridConfig c = Config(0.05);
  c.occupied_logodds = 0.3f;
  LogOddsGrid a(c);
  for (int i = 0; i < 40; ++i) {
    const double t = 0.157 * i;
    a.InsertBeam({0.1, -0.2}, {0.1 + 5.0 * std::cos(t), -0.2 + 4.0 * std::sin(t)}, i % 3 != 0);
  }
  a.Add(-70, 3, 0.2f);  // below the threshold
  a.Add(-71, 3, 0.4f);  // above it
  LogOddsGrid b = a;    // shares every tile
  for (int i = 0; i < 10; ++i) b.InsertBeam({0.0, 0.0}, {3.0, 0.3 * i - 1.5}, true);
  for (const LogOddsGrid* g : {&a, &b}) {
    Eigen::Vector2i lo, hi;
    g->Bounds(lo, hi);
    int occupied = 0;
    for (int y = lo.y(); y < hi.y(); ++y)
      for (int x = lo.x() - 3; x < hi.x(); x += 7) {
        const std::uint32_t bits = g->OccupiedBits(x, y, 7);
        for (int j = 0; j < 7; ++j) {
          const bool expect = g->LogOdds(x + j, y) > c.occupied_logodds;
          ASSERT_EQ(((bits >> j) & 1u) != 0, expect) << "cell " << x + j << ", " << y;
          occupied += expect;
        }
      }
    EXPECT_GT(occupied, 20);
  }
  EXPECT_EQ(a.OccupiedBits(-71, 3, 2), 0b01u);
}

// Tile::HitMean's contract, which the scan matcher relies on: a cell without end points has a zero
// offset, whatever else was written to it (misses, Add, copies); a cell with end points has a count.
TEST(LogOddsGrid, CellsWithoutEndPointsHaveAZeroMeanOffset) {
  LogOddsGrid a(Config(0.05));
  for (int i = 0; i < 60; ++i) {
    const double t = 0.11 * i;
    a.InsertBeam({0.03, -0.07}, {0.03 + 4.0 * std::cos(t), -0.07 + 3.0 * std::sin(t)}, i % 4 != 0);
  }
  a.Add(-50, 7, 2.0f);  // occupied without an end point
  LogOddsGrid b = a;
  for (int i = 0; i < 10; ++i) b.InsertBeam({0.0, 0.0}, {2.0 + 0.013 * i, 0.2 * i - 1.0}, true);
  for (const LogOddsGrid* g : {&a, &b}) {
    Eigen::Vector2i lo, hi;
    g->Bounds(lo, hi);
    int with_points = 0;
    for (int y = lo.y(); y < hi.y(); ++y)
      for (int x = lo.x(); x < hi.x(); ++x) {
        const Tile* t = g->TileOf(x, y);
        if (t == nullptr) continue;
        const Tile::HitMean& m = t->hits[static_cast<std::size_t>(TileIndex(x, y))];
        if (m.count == 0) {
          ASSERT_EQ(m.dx, 0) << "cell " << x << ", " << y;
          ASSERT_EQ(m.dy, 0) << "cell " << x << ", " << y;
        }
        with_points += m.count > 0;
      }
    EXPECT_GT(with_points, 30);
  }
  EXPECT_EQ(a.HitMean(-50, 7), a.CellCenter({-50, 7}));
}

TEST(LogOddsGrid, BadConfigIsRejected) {
  GridConfig c;
  c.resolution_m = 0.0;
  EXPECT_THROW(LogOddsGrid{c}, std::invalid_argument);
  c = GridConfig{};
  c.miss_logodds = 0.5f;
  EXPECT_THROW(LogOddsGrid{c}, std::invalid_argument);
  c = GridConfig{};
  c.occupied_logodds = c.clamp_logodds;  // no cell could ever be occupied
  EXPECT_THROW(LogOddsGrid{c}, std::invalid_argument);
}

TEST(LogOddsGrid, ConvertsToProbabilityGrid) {
  LogOddsGrid g(Config(0.5));
  g.Add(-1, 2, 0.0f + 2.0f);
  g.Add(0, 0, -1.0f);
  const OccupancyGrid o = g.ToOccupancyGrid();
  EXPECT_DOUBLE_EQ(o.resolution_m, 0.5);
  EXPECT_EQ(o.width, 2 * kTileSize);
  EXPECT_EQ(o.height, kTileSize);
  const auto c = o.WorldToCell({-0.25, 1.25});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(o.at(c->x(), c->y()), 1.0 - 1.0 / (1.0 + std::exp(2.0)), 1e-6);
  const auto f = o.WorldToCell({0.1, 0.1});
  EXPECT_NEAR(o.at(f->x(), f->y()), 1.0 - 1.0 / (1.0 + std::exp(-1.0)), 1e-6);
  const auto u = o.WorldToCell({1.1, 0.1});
  EXPECT_EQ(o.at(u->x(), u->y()), OccupancyGrid::kUnknown);
}

}  // namespace
}  // namespace mwf::slam::grid
