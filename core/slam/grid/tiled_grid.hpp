// Occupancy grid in log-odds, stored as 64×64-cell tiles shared copy-on-write between copies
// (particles of a Rao-Blackwellized filter, Grisetti et al. 2007 §IV: "map sharing" — here by tiles
// instead of GMapping's tree of patches). The grid grows as cells outside it are written; all grids
// copied from one another charge one TileBudget so a memory bound holds for the whole filter.
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/types/occupancy_grid.hpp"

namespace mwf::slam::grid {

constexpr int kTileBits = 6;
constexpr int kTileSize = 1 << kTileBits;  // cells per tile side
constexpr int kTileCells = kTileSize * kTileSize;

// Thrown when a write would exceed the configured memory or extent bound.
class MapMemoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One tile's cells, row-major (index = ly * kTileSize + lx). 0 log-odds = never observed. Each
// cell also keeps the mean of the beam end points that fell in it (as GMapping's PointAccumulator),
// as an offset from the cell centre in units of resolution / kMeanScale, and their count.
// `occupied` mirrors the log-odds as one bit per cell (bit lx of row ly set ⇔ log-odds above
// GridConfig::occupied_logodds), so a scan matcher tests a row of a kernel with one load.
struct Tile {
  static constexpr float kMeanScale = 60000.0f;
  static_assert(kTileSize == 64, "a row of `occupied` is one 64-bit word");
  std::array<float, kTileCells> logodds{};
  std::array<std::uint64_t, kTileSize> occupied{};
  // End-point mean and count of one cell, together so a matcher reads them with one cache line.
  // Contract: dx = dy = 0 while count = 0 (the mean is only written with its count, which never goes
  // back to 0), so a matcher may add the offset of a cell without end points unconditionally.
  struct HitMean {
    std::int16_t dx = 0, dy = 0;
    std::uint16_t count = 0;
  };
  std::array<HitMean, kTileCells> hits{};
};
constexpr int TileIndex(int ix, int iy) {
  return ((iy & (kTileSize - 1)) << kTileBits) | (ix & (kTileSize - 1));
}
// Sets or clears the occupancy bit of cell (ix, iy) of tile t (branch-free).
inline void SetOccupiedBit(Tile& t, int ix, int iy, bool occupied) {
  const std::uint64_t bit = std::uint64_t{1} << (ix & (kTileSize - 1));
  std::uint64_t& row = t.occupied[static_cast<std::size_t>(iy & (kTileSize - 1))];
  row = (row & ~bit) | (static_cast<std::uint64_t>(occupied) << (ix & (kTileSize - 1)));
}

// Counts the live tiles of every grid sharing it (unique storage, shared tiles counted once).
// Thread-safe. Between BeginPhase and EndPhase (see LogOddsGrid::BeginConcurrentWrites) the bound
// is checked against the live tiles at the phase start plus every tile acquired since, and the peak
// is that sum at EndPhase: tiles freed during the phase do not count, so whether the bound is hit and
// the peak reported do not depend on how threads interleave.
class TileBudget {
 public:
  // max_bytes: bound on live tile storage; 0 means no bound.
  explicit TileBudget(std::size_t max_bytes = 0) : max_bytes_(max_bytes) {}
  TileBudget(const TileBudget&) = delete;
  TileBudget& operator=(const TileBudget&) = delete;
  // Records one more live tile; throws MapMemoryError (naming the bound) when it would not fit.
  void Acquire();
  void Release() { live_tiles_.fetch_sub(1, std::memory_order_relaxed); }
  // Not thread-safe against Acquire: called between phases, by one thread.
  void BeginPhase();
  void EndPhase();
  std::size_t live_tiles() const { return live_tiles_.load(std::memory_order_relaxed); }
  std::size_t peak_tiles() const { return peak_tiles_; }
  std::size_t live_bytes() const { return live_tiles() * kTileBytes; }
  std::size_t max_bytes() const { return max_bytes_; }
  static constexpr std::size_t kTileBytes = sizeof(Tile);  // bytes of one tile

 private:
  [[noreturn]] void ThrowBound(std::size_t live) const;
  std::size_t max_bytes_;
  std::atomic<std::size_t> live_tiles_{0};
  std::size_t peak_tiles_ = 0;
  bool in_phase_ = false;
  std::size_t phase_base_ = 0;                  // live tiles at BeginPhase
  std::atomic<std::size_t> phase_acquired_{0};  // tiles acquired since BeginPhase
};


struct GridConfig {
  double resolution_m = 0.02;     // cell side
  float hit_logodds = 0.85f;      // added to a cell holding a beam end point
  // Added to a cell a beam passed through. A third of hit_logodds, so a cell is occupied when more
  // than a quarter of the beams that reached it ended in it: GMapping's rule (ScanMatcherMap cells
  // are occupied when hits / visits > occ_thresh = 0.25, i.e. 3·hits > misses). A stronger miss
  // (OctoMap's -0.4) erodes walls seen at grazing angles, which in a featureless corridor pulls the
  // matches back along it (worlds/plain_corridor.yaml: ATE 0.31 m against 0.075 m).
  float miss_logodds = -0.85f / 3.0f;
  float clamp_logodds = 5.0f;     // cells stay in [-clamp, +clamp]
  float occupied_logodds = 0.0f;  // a cell is occupied (for matching) when its log-odds is above this
  double max_memory_mb = 1024.0;  // bound on live tile storage of all grids sharing a budget; 0 = none
  double max_extent_m = 4000.0;   // bound on the side of the grid's bounding box
  bool operator==(const GridConfig&) const = default;
};

// One limit of a config field: `ok` false means the field `key` (its key path in the config's YAML,
// e.g. "resolution_m") is outside what `expected` says ("a finite number > 0"). A config's check
// function calls it once per limit, in a fixed order; it throws when !ok, so the first field out of
// range is the one reported (a loader adds the file position, a constructor throws
// std::invalid_argument).
using LimitCheck = std::function<void(bool ok, const std::string& key, const std::string& expected)>;

// The limits of a GridConfig's fields, each passed to `check` (the one statement of them).
void CheckGridConfig(const GridConfig& c, const LimitCheck& check);
// CheckGridConfig with a check that throws std::invalid_argument "grid config: KEY: expected ...".
void CheckGridConfig(const GridConfig& c);

// Integer cell coordinates: cell (ix, iy) covers [ix·res, (ix+1)·res) × [iy·res, (iy+1)·res) in the
// map frame. Any integer is a valid cell; cells outside the stored area read as unknown (0).
class LogOddsGrid {
 public:
  // A new, empty grid with its own budget (bounded by config.max_memory_mb).
  explicit LogOddsGrid(const GridConfig& config);
  // Copies share every tile (O(number of tiles)); the first write to a shared tile clones it.
  LogOddsGrid(const LogOddsGrid&) = default;
  LogOddsGrid& operator=(const LogOddsGrid&) = default;
  LogOddsGrid(LogOddsGrid&&) = default;
  LogOddsGrid& operator=(LogOddsGrid&&) = default;

  const GridConfig& config() const { return config_; }
  double resolution() const { return config_.resolution_m; }
  // Cell containing a map-frame point.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor(p.x() * inv_res_)), static_cast<int>(std::floor(p.y() * inv_res_))};
  }
  // Centre of a cell in the map frame.
  Eigen::Vector2d CellCenter(const Eigen::Vector2i& c) const {
    return {(c.x() + 0.5) * config_.resolution_m, (c.y() + 0.5) * config_.resolution_m};
  }
  // Log-odds of a cell; 0 for never observed or outside the stored area.
  float LogOdds(int ix, int iy) const {
    const unsigned tx = static_cast<unsigned>((ix >> kTileBits) - tile_x0_);
    const unsigned ty = static_cast<unsigned>((iy >> kTileBits) - tile_y0_);
    if (tx >= static_cast<unsigned>(tiles_w_) || ty >= static_cast<unsigned>(tiles_h_)) return 0.0f;
    const Tile* t = tiles_[ty * static_cast<unsigned>(tiles_w_) + tx].get();
    if (t == nullptr) return 0.0f;
    return t->logodds[static_cast<std::size_t>(TileIndex(ix, iy))];
  }
  // Occupancy bits of the `width` (1..32) cells x_lo .. x_lo + width - 1 of row y: bit j is cell
  // x_lo + j. Cells never written are not occupied.
  std::uint32_t OccupiedBits(int x_lo, int y, int width) const {
    const std::uint64_t mask = (std::uint64_t{1} << width) - 1;
    const int lx = x_lo & (kTileSize - 1);
    const Tile* a = TileOf(x_lo, y);
    std::uint64_t bits = a ? a->occupied[static_cast<std::size_t>(y & (kTileSize - 1))] >> lx : 0;
    if (lx + width > kTileSize) {  // the run continues in the next tile to the right
      const Tile* b = TileOf(x_lo + width - 1, y);
      if (b) bits |= b->occupied[static_cast<std::size_t>(y & (kTileSize - 1))] << (kTileSize - lx);
    }
    return static_cast<std::uint32_t>(bits & mask);
  }
  // The tile holding cell (ix, iy), or nullptr when never written.
  const Tile* TileOf(int ix, int iy) const {
    const unsigned tx = static_cast<unsigned>((ix >> kTileBits) - tile_x0_);
    const unsigned ty = static_cast<unsigned>((iy >> kTileBits) - tile_y0_);
    if (tx >= static_cast<unsigned>(tiles_w_) || ty >= static_cast<unsigned>(tiles_h_)) return nullptr;
    return tiles_[ty * static_cast<unsigned>(tiles_w_) + tx].get();
  }
  // Mean of the end points recorded in a cell (map frame); the cell centre when it has none.
  Eigen::Vector2d HitMean(int ix, int iy) const;
  // Adds `delta` to a cell (clamped), growing the grid and cloning a shared tile first.
  void Add(int ix, int iy, float delta);
  // Beam from cell `from` to cell `to` (Bresenham): every cell before `to` gets miss_logodds, `to`
  // gets hit_logodds when end_is_hit, else miss_logodds too.
  void InsertRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool end_is_hit);
  // Beam from map-frame point `origin` to `end`: InsertRay over their cells, and when end_is_hit the
  // end point joins its cell's hit mean.
  void InsertBeam(const Eigen::Vector2d& origin, const Eigen::Vector2d& end, bool end_is_hit);
  // Makes the stored area cover the box [lo, hi] of cells (throws MapMemoryError past max_extent_m).
  void Reserve(const Eigen::Vector2i& lo, const Eigen::Vector2i& hi);

  // Concurrent writes to grids that share tiles, one thread per grid: call BeginConcurrentWrites on
  // every grid of the budget (and the budget's BeginPhase) from one thread, write each grid from its
  // own thread, then EndConcurrentWrites likewise. In between, a grid writes in place only the tiles
  // it held alone at the start and clones every other tile it writes (so reference counts that other
  // threads change are never read to decide), and the grid must not be copied. Outside a phase a
  // write clones a tile only while another grid still holds it. The cells written are the same
  // either way.
  void BeginConcurrentWrites();
  void EndConcurrentWrites();

  // Number of allocated tiles this grid refers to.
  std::size_t TileCount() const;
  // Number of tiles this grid shares (same storage) with `other` at the same place.
  std::size_t SharedTileCount(const LogOddsGrid& other) const;
  const TileBudget& budget() const { return *budget_; }
  TileBudget& budget() { return *budget_; }  // shared by every copy of this grid
  // Bounding box of allocated tiles in cells (lo inclusive, hi exclusive); empty grid gives lo == hi.
  void Bounds(Eigen::Vector2i& lo, Eigen::Vector2i& hi) const;
  // Dense probability grid over the allocated tiles (unknown cells -1, else 1 - 1/(1+e^l)).
  OccupancyGrid ToOccupancyGrid() const;

 private:
  std::size_t SlotIndex(int tx, int ty) const {
    return static_cast<std::size_t>(ty - tile_y0_) * tiles_w_ + (tx - tile_x0_);
  }
  Tile& Writable(int tx, int ty);  // allocates or clones when shared (slot must exist)

  std::shared_ptr<Tile> NewTile(const Tile* copy_from);
  void Ray(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool end_is_hit, const Eigen::Vector2d* end_point);

  GridConfig config_;
  double inv_res_;
  std::shared_ptr<TileBudget> budget_;
  int tile_x0_ = 0, tile_y0_ = 0;  // absolute tile coords of slot (0, 0)
  int tiles_w_ = 0, tiles_h_ = 0;
  std::vector<std::shared_ptr<Tile>> tiles_;  // tiles_h_ rows of tiles_w_
  // During concurrent writes: per slot of tiles_, 1 when the tile was shared at the phase start and
  // has not been cloned yet; empty outside a phase.
  std::vector<std::uint8_t> clone_first_;
  bool concurrent_ = false;
};

}  // namespace mwf::slam::grid
