// Probability grid of a submap (Hess et al. 2016, Sec. III-B): cells hold the probability that they
// are occupied, updated by odds multiplication with clamping, stored as 15-bit values like
// Cartographer's: 0 = unknown, 1..32767 ↔ [min_probability, max_probability] linearly. The grid
// grows as data arrive; its frame is the submap frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace mwf::slam::graph {

// Thrown when a grid would grow past its bounds (GridLimits); the message names the config key.
class GridMemoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bounds on one grid's growth (SubmapConfig::max_extent_m and max_grid_memory_mb).
struct GridLimits {
  double max_extent_m = 2000.0;       // side of the grid's bounding box
  double max_memory_mb = 512.0;       // its cells, 2 bytes each
};

// Lookup table that maps a cell value to its value after one odds update.
using UpdateTable = std::vector<std::uint16_t>;

class ProbabilityGrid {
 public:
  static constexpr std::uint16_t kUnknown = 0;
  static constexpr std::uint16_t kMaxValue = 32767;
  static constexpr std::uint16_t kUpdateMarker = 32768;

  ProbabilityGrid(double resolution_m, double min_probability, double max_probability, const GridLimits& limits = {});

  double resolution() const { return resolution_m_; }
  // Bytes held by the cells.
  std::size_t MemoryBytes() const { return cells_.size() * sizeof(std::uint16_t); }
  // Lower-left corner of cell (0, 0) in the submap frame.
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double min_probability() const { return min_p_; }
  double max_probability() const { return max_p_; }

  // Index of the cell containing `p` (submap frame); may lie outside the grid. Coordinates are
  // clamped to ±kMaxCellIndex (a non-finite one to -kMaxCellIndex), so any point gives a valid
  // index and index arithmetic within ±kMaxCellIndex cannot overflow.
  static constexpr int kMaxCellIndex = 1 << 29;
  Eigen::Vector2i CellIndex(const Eigen::Vector2d& p) const;
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  // Centre of cell (ix, iy) in the submap frame.
  Eigen::Vector2d CellCenter(int ix, int iy) const;
  // Grows the grid (keeping its contents) so the box [lo, hi] lies inside it, with a margin. Throws
  // GridMemoryError (naming submaps.max_extent_m or submaps.max_grid_memory_mb) when the grown grid
  // would pass its limits or a corner is not finite; the grid is unchanged then.
  void GrowToInclude(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

  // Raw value of a cell (kUnknown outside the grid).
  std::uint16_t Value(int ix, int iy) const {
    return Contains(ix, iy) ? static_cast<std::uint16_t>(cells_[Index(ix, iy)] & kMaxValue) : kUnknown;
  }
  bool IsKnown(int ix, int iy) const { return Value(ix, iy) != kUnknown; }
  // Occupancy probability of a cell; unknown cells and cells outside read as min_probability.
  double Probability(int ix, int iy) const { return ValueToProbability(Value(ix, iy)); }
  double ValueToProbability(std::uint16_t v) const {
    return v == kUnknown ? min_p_ : min_p_ + (v - 1) * (max_p_ - min_p_) / (kMaxValue - 1);
  }
  std::uint16_t ProbabilityToValue(double p) const;
  // Sets a cell's probability (clamped); the cell must be inside the grid.
  void SetProbability(int ix, int iy, double p) { cells_[Index(ix, iy)] = ProbabilityToValue(p); }

  // Update table multiplying the odds of a cell by `odds` (an unknown cell takes probability
  // odds/(1+odds)); entries carry kUpdateMarker so a cell is updated at most once per insertion.
  UpdateTable ComputeUpdateTable(double odds) const;
  // Applies `table` to a cell inside the grid unless it was already updated since FinishUpdate().
  void ApplyUpdate(int ix, int iy, const UpdateTable& table) {
    std::uint16_t& cell = cells_[Index(ix, iy)];
    if (cell >= kUpdateMarker) return;
    cell = table[cell];
    updated_.push_back(Index(ix, iy));
  }
  // Clears the update markers (ends one insertion).
  void FinishUpdate();

 private:
  std::size_t Index(int ix, int iy) const { return static_cast<std::size_t>(iy) * width_ + ix; }

  double resolution_m_;
  double min_p_, max_p_;
  GridLimits limits_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0, height_ = 0;
  std::vector<std::uint16_t> cells_;
  std::vector<std::size_t> updated_;
};

// Odds p/(1-p).
inline double Odds(double p) { return p / (1.0 - p); }

}  // namespace mwf::slam::graph
