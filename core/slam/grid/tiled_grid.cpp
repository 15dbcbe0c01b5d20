#include "core/slam/grid/tiled_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace mwf::slam::grid {

void TileBudget::ThrowBound(std::size_t live) const {
  std::ostringstream e;
  e << "occupancy grid memory bound exceeded: " << live << " live tiles of " << kTileSize << "x" << kTileSize
    << " cells (" << live * kTileBytes / 1048576.0 << " MB) and one more would pass the bound of "
    << max_bytes_ / 1048576.0 << " MB (max_memory_mb); raise it, use a coarser resolution or fewer particles";
  throw MapMemoryError(e.str());
}

void TileBudget::Acquire() {
  if (in_phase_) {
    const std::size_t counted = phase_base_ + phase_acquired_.fetch_add(1, std::memory_order_relaxed);
    if (max_bytes_ > 0 && (counted + 1) * kTileBytes > max_bytes_) {
      phase_acquired_.fetch_sub(1, std::memory_order_relaxed);
      ThrowBound(counted);
    }
    live_tiles_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const std::size_t live = live_tiles();
  if (max_bytes_ > 0 && (live + 1) * kTileBytes > max_bytes_) ThrowBound(live);
  live_tiles_.fetch_add(1, std::memory_order_relaxed);
  peak_tiles_ = std::max(peak_tiles_, live + 1);
}

void TileBudget::BeginPhase() {
  in_phase_ = true;
  phase_base_ = live_tiles();
  phase_acquired_.store(0, std::memory_order_relaxed);
}

void TileBudget::EndPhase() {
  if (!in_phase_) return;
  in_phase_ = false;
  peak_tiles_ = std::max(peak_tiles_, phase_base_ + phase_acquired_.load(std::memory_order_relaxed));
}

void CheckGridConfig(const GridConfig& c, const LimitCheck& check) {
  check(std::isfinite(c.resolution_m) && c.resolution_m >= 1e-3 && c.resolution_m <= 10.0, "resolution_m",
        "a number in [0.001, 10] (m)");
  check(std::isfinite(c.hit_logodds) && c.hit_logodds > 0.0f, "hit_logodds", "a finite number > 0");
  check(std::isfinite(c.miss_logodds) && c.miss_logodds < 0.0f, "miss_logodds", "a finite number < 0");
  check(std::isfinite(c.clamp_logodds) && c.clamp_logodds > 0.0f, "clamp_logodds", "a finite number > 0");
  check(std::isfinite(c.occupied_logodds) && std::abs(c.occupied_logodds) < c.clamp_logodds, "occupied_logodds",
        "a number strictly between -clamp_logodds and clamp_logodds");
  check(std::isfinite(c.max_memory_mb) && c.max_memory_mb >= 0.0, "max_memory_mb", "a finite number >= 0 (0 = no bound)");
  check(std::isfinite(c.max_extent_m) && c.max_extent_m > 0.0, "max_extent_m", "a finite number > 0");
}

void CheckGridConfig(const GridConfig& c) {
  CheckGridConfig(c, [](bool ok, const std::string& key, const std::string& expected) {
    if (!ok) throw std::invalid_argument("grid config: " + key + ": expected " + expected);
  });
}

LogOddsGrid::LogOddsGrid(const GridConfig& config)
    : config_(config),
      inv_res_(1.0 / config.resolution_m),
      budget_(std::make_shared<TileBudget>(static_cast<std::size_t>(config.max_memory_mb * 1048576.0))) {
  CheckGridConfig(config_);
}

std::shared_ptr<Tile> LogOddsGrid::NewTile(const Tile* copy_from) {
  budget_->Acquire();
  Tile* t = nullptr;
  try {
    t = copy_from ? new Tile(*copy_from) : new Tile();
  } catch (...) {
    budget_->Release();
    throw;
  }
  // Should the control block's allocation fail, shared_ptr calls the deleter itself (which releases).
  return std::shared_ptr<Tile>(t, [budget = budget_](Tile* p) {
    delete p;
    budget->Release();
  });
}

Tile& LogOddsGrid::Writable(int tx, int ty) {
  const std::size_t i = SlotIndex(tx, ty);
  std::shared_ptr<Tile>& slot = tiles_[i];
  if (!slot) {
    slot = NewTile(nullptr);
  } else if (concurrent_) {
    if (clone_first_[i] != 0) {
      slot = NewTile(slot.get());  // shared at the phase start: the other grids keep the old tile
      clone_first_[i] = 0;
    }
  } else if (slot.use_count() > 1) {
    slot = NewTile(slot.get());  // copy-on-write: the other grids keep the old tile
  }
  return *slot;
}

void LogOddsGrid::BeginConcurrentWrites() {
  clone_first_.assign(tiles_.size(), 0);
  for (std::size_t i = 0; i < tiles_.size(); ++i) clone_first_[i] = tiles_[i] && tiles_[i].use_count() > 1;
  concurrent_ = true;
}

void LogOddsGrid::EndConcurrentWrites() {
  concurrent_ = false;
  clone_first_.clear();
  clone_first_.shrink_to_fit();
}

void LogOddsGrid::Reserve(const Eigen::Vector2i& lo, const Eigen::Vector2i& hi) {
  const int tx_lo = std::min(lo.x(), hi.x()) >> kTileBits, tx_hi = std::max(lo.x(), hi.x()) >> kTileBits;
  const int ty_lo = std::min(lo.y(), hi.y()) >> kTileBits, ty_hi = std::max(lo.y(), hi.y()) >> kTileBits;
  if (tiles_w_ > 0 && tx_lo >= tile_x0_ && ty_lo >= tile_y0_ && tx_hi < tile_x0_ + tiles_w_ &&
      ty_hi < tile_y0_ + tiles_h_)
    return;
  int nx0 = tiles_w_ > 0 ? std::min(tile_x0_, tx_lo) : tx_lo;
  int ny0 = tiles_w_ > 0 ? std::min(tile_y0_, ty_lo) : ty_lo;
  int nx1 = tiles_w_ > 0 ? std::max(tile_x0_ + tiles_w_ - 1, tx_hi) : tx_hi;
  int ny1 = tiles_w_ > 0 ? std::max(tile_y0_ + tiles_h_ - 1, ty_hi) : ty_hi;
  const double tile_m = kTileSize * config_.resolution_m;
  const double extent_m = std::max(nx1 - nx0 + 1, ny1 - ny0 + 1) * tile_m;
  if (extent_m > config_.max_extent_m) {
    std::ostringstream e;
    e << "occupancy grid would grow to " << extent_m << " m across (cells " << lo.transpose() << " .. "
      << hi.transpose() << "), beyond max_extent_m = " << config_.max_extent_m
      << " m; a pose or range is implausible, or raise the bound";
    throw MapMemoryError(e.str());
  }
  // Grow with a margin of a quarter of the size on the growing sides so growth is amortised.
  const int mx = std::max(2, (nx1 - nx0 + 1) / 4), my = std::max(2, (ny1 - ny0 + 1) / 4);
  if (tiles_w_ > 0) {
    if (nx0 < tile_x0_) nx0 -= mx;
    if (ny0 < tile_y0_) ny0 -= my;
    if (nx1 >= tile_x0_ + tiles_w_) nx1 += mx;
    if (ny1 >= tile_y0_ + tiles_h_) ny1 += my;
  }
  const int nw = nx1 - nx0 + 1, nh = ny1 - ny0 + 1;
  std::vector<std::shared_ptr<Tile>> grown(static_cast<std::size_t>(nw) * nh);
  std::vector<std::uint8_t> grown_flags(concurrent_ ? grown.size() : 0, 0);
  for (int ty = 0; ty < tiles_h_; ++ty)
    for (int tx = 0; tx < tiles_w_; ++tx) {
      const std::size_t from = static_cast<std::size_t>(ty) * tiles_w_ + tx;
      const std::size_t to = static_cast<std::size_t>(ty + tile_y0_ - ny0) * nw + (tx + tile_x0_ - nx0);
      grown[to] = std::move(tiles_[from]);
      if (concurrent_) grown_flags[to] = clone_first_[from];
    }
  tiles_ = std::move(grown);
  if (concurrent_) clone_first_ = std::move(grown_flags);
  tile_x0_ = nx0;
  tile_y0_ = ny0;
  tiles_w_ = nw;
  tiles_h_ = nh;
}

void LogOddsGrid::Add(int ix, int iy, float delta) {
  Reserve({ix, iy}, {ix, iy});
  Tile& t = Writable(ix >> kTileBits, iy >> kTileBits);
  float& v = t.logodds[static_cast<std::size_t>(TileIndex(ix, iy))];
  v = std::clamp(v + delta, -config_.clamp_logodds, config_.clamp_logodds);
  SetOccupiedBit(t, ix, iy, v > config_.occupied_logodds);
}

Eigen::Vector2d LogOddsGrid::HitMean(int ix, int iy) const {
  const Eigen::Vector2d c = CellCenter({ix, iy});
  const Tile* t = TileOf(ix, iy);
  if (t == nullptr) return c;
  const Tile::HitMean& m = t->hits[static_cast<std::size_t>(TileIndex(ix, iy))];
  if (m.count == 0) return c;
  const double k = config_.resolution_m / Tile::kMeanScale;
  return {c.x() + k * m.dx, c.y() + k * m.dy};
}

void LogOddsGrid::InsertRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool end_is_hit) {
  Ray(from, to, end_is_hit, nullptr);
}

void LogOddsGrid::InsertBeam(const Eigen::Vector2d& origin, const Eigen::Vector2d& end, bool end_is_hit) {
  Ray(CellOf(origin), CellOf(end), end_is_hit, end_is_hit ? &end : nullptr);
}

void LogOddsGrid::Ray(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool end_is_hit,
                      const Eigen::Vector2d* end_point) {
  Reserve(from, to);
  const float miss = config_.miss_logodds, hit = config_.hit_logodds, clamp = config_.clamp_logodds;
  const float occ = config_.occupied_logodds;
  // Bresenham's line algorithm over all octants, in its symmetric error form: e2 = 2·err ≥ −ady
  // steps x, e2 ≤ adx steps y. The major axis steps at every cell (with adx ≥ ady the error never
  // falls below −ady/2, so e2 ≥ −ady always; likewise for y), so the walk is specialised by major
  // axis, and the cells before `to` number max(adx, ady) and are counted down instead of compared
  // with `to`. The walk keeps the minor-axis test as one decision variable, x-major
  // E = 2·err − adx (step y when E ≤ 0) and y-major F = 2·err + ady (step x when F ≥ 0), updated by one
  // of two constants: the same sequence of cells, with a shorter chain of dependent instructions per
  // cell than updating err (BM_InsertScan/1: 580 -> 439 µs).
  // The cells before `to` get `miss` (< 0, so only the lower clamp can apply); the walk runs tile by
  // tile on a tile-local cell index, so the copy-on-write lookup happens once per tile entered:
  // within this call no copy of the grid can be made, so a tile made writable stays exclusively ours.
  const int adx = std::abs(to.x() - from.x()), ady = std::abs(to.y() - from.y());
  const int sx = from.x() < to.x() ? 1 : -1, sy = from.y() < to.y() ? 1 : -1;
  auto walk = [&](auto x_major) {
    constexpr bool kXMajor = decltype(x_major)::value;
    // err starts at adx − ady.
    int decision = kXMajor ? adx - 2 * ady : 2 * adx - ady;
    const int on_step = 2 * adx - 2 * ady, off_step = kXMajor ? -2 * ady : 2 * adx;
    // Within a tile the walk moves one cell index: a major step adds `major`, a step on both axes
    // `both`. The steps left to the tile's border are counted on each axis, as the index alone
    // wraps into the next row instead of leaving the tile (BM_InsertScan/1 414 → 352 µs against
    // stepping two local coordinates, lowest of 5 interleaved runs, 2026-12-18).
    const int major = kXMajor ? sx : sy * kTileSize, both = sx + sy * kTileSize;
    // A y-major ray's cells lie a row (kTileSize floats) apart, each on a cache line of its own, and
    // the loads of their log-odds wait on memory (30 particles' maps do not stay in cache): the cell
    // kPrefetchCells ahead (at the ray's slope, to within a cell; wrapped into the tile near its
    // border) is prefetched: BM_InsertScan/30 597 → 542 µs and BM_FilterUpdate/30 about 5 % faster
    // (2026-12-18); x-major rays walk along rows, which the hardware prefetches already.
    constexpr std::int64_t kPrefetchCells = 24;
    const int ahead = kXMajor ? 0
                              : static_cast<int>(kPrefetchCells * sy * kTileSize +
                                                 kPrefetchCells * adx / std::max(ady, 1) * sx);  // |ahead| < 1600
    int x = from.x(), y = from.y();
    for (int n = kXMajor ? adx : ady; n > 0;) {
      const int tx = x >> kTileBits, ty = y >> kTileBits;
      Tile& t = Writable(tx, ty);
      const int lmajor = (kXMajor ? x : y) & (kTileSize - 1), lminor = (kXMajor ? y : x) & (kTileSize - 1);
      const int steps = std::min(n, (kXMajor ? sx : sy) > 0 ? kTileSize - lmajor : lmajor + 1);
      const int minor_inside = (kXMajor ? sy : sx) > 0 ? kTileSize - 1 - lminor : lminor;  // minor steps within
      int i = ((y & (kTileSize - 1)) << kTileBits) | (x & (kTileSize - 1));
      int minor_steps = 0, k = 0;
      do {
        const std::size_t u = static_cast<std::size_t>(i);
        if constexpr (!kXMajor) __builtin_prefetch(&t.logodds[static_cast<std::size_t>(i + ahead) & (kTileCells - 1)], 1);
        const float before = t.logodds[u];
        const float v = std::max(before + miss, -clamp);
        t.logodds[u] = v;
        // A miss only lowers the log-odds, so the bit can only clear; that is rare along a ray.
        if (before > occ && v <= occ) SetOccupiedBit(t, i & (kTileSize - 1), i >> kTileBits, false);
        const bool minor_step = kXMajor ? decision <= 0 : decision >= 0;
        decision += minor_step ? on_step : off_step;
        i += minor_step ? both : major;
        minor_steps += minor_step;
        ++k;
      } while (k < steps && minor_steps <= minor_inside);
      n -= k;
      if constexpr (kXMajor) {
        x += sx * k;
        y += sy * minor_steps;
      } else {
        x += sx * minor_steps;
        y += sy * k;
      }
    }
  };
  if (adx >= ady) walk(std::true_type{});
  else walk(std::false_type{});
  Tile& last = Writable(to.x() >> kTileBits, to.y() >> kTileBits);
  const std::size_t i = static_cast<std::size_t>(TileIndex(to.x(), to.y()));
  last.logodds[i] = std::clamp(last.logodds[i] + (end_is_hit ? hit : miss), -clamp, clamp);
  SetOccupiedBit(last, to.x(), to.y(), last.logodds[i] > occ);
  if (end_point != nullptr) {
    // Running mean of the end points in the cell, quantised relative to the cell centre.
    Tile::HitMean& m = last.hits[i];
    const Eigen::Vector2d off = (*end_point - CellCenter(to)) * (Tile::kMeanScale / config_.resolution_m);
    const int n = std::min<int>(m.count + 1, 65535);
    m.count = static_cast<std::uint16_t>(n);
    const double mx = m.dx + (std::clamp(off.x(), -30000.0, 30000.0) - m.dx) / n;
    const double my = m.dy + (std::clamp(off.y(), -30000.0, 30000.0) - m.dy) / n;
    m.dx = static_cast<std::int16_t>(std::lround(mx));
    m.dy = static_cast<std::int16_t>(std::lround(my));
  }
}

std::size_t LogOddsGrid::TileCount() const {
  return static_cast<std::size_t>(std::count_if(tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr; }));
}

std::size_t LogOddsGrid::SharedTileCount(const LogOddsGrid& other) const {
  std::size_t n = 0;
  for (int ty = 0; ty < tiles_h_; ++ty)
    for (int tx = 0; tx < tiles_w_; ++tx) {
      const Tile* a = tiles_[static_cast<std::size_t>(ty) * tiles_w_ + tx].get();
      const int ox = tx + tile_x0_ - other.tile_x0_, oy = ty + tile_y0_ - other.tile_y0_;
      if (a == nullptr || ox < 0 || oy < 0 || ox >= other.tiles_w_ || oy >= other.tiles_h_) continue;
      if (other.tiles_[static_cast<std::size_t>(oy) * other.tiles_w_ + ox].get() == a) ++n;
    }
  return n;
}

void LogOddsGrid::Bounds(Eigen::Vector2i& lo, Eigen::Vector2i& hi) const {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool any = false;
  for (int ty = 0; ty < tiles_h_; ++ty)
    for (int tx = 0; tx < tiles_w_; ++tx) {
      if (!tiles_[static_cast<std::size_t>(ty) * tiles_w_ + tx]) continue;
      if (!any) {
        x0 = x1 = tx;
        y0 = y1 = ty;
        any = true;
      }
      x0 = std::min(x0, tx), x1 = std::max(x1, tx), y0 = std::min(y0, ty), y1 = std::max(y1, ty);
    }
  if (!any) {
    lo = hi = Eigen::Vector2i::Zero();
    return;
  }
  lo = {(x0 + tile_x0_) * kTileSize, (y0 + tile_y0_) * kTileSize};
  hi = {(x1 + 1 + tile_x0_) * kTileSize, (y1 + 1 + tile_y0_) * kTileSize};
}

OccupancyGrid LogOddsGrid::ToOccupancyGrid() const {
  Eigen::Vector2i lo, hi;
  Bounds(lo, hi);
  const double r = config_.resolution_m;
  OccupancyGrid g(r, Pose2{lo.x() * r, lo.y() * r, 0.0}, hi.x() - lo.x(), hi.y() - lo.y());
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const float l = LogOdds(ix + lo.x(), iy + lo.y());
      if (l != 0.0f) g.at(ix, iy) = 1.0f - 1.0f / (1.0f + std::exp(l));
    }
  return g;
}

}  // namespace mwf::slam::grid
