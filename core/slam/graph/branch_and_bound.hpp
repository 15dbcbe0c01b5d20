// Loop-closure scan matching by branch and bound over precomputed multi-resolution grids
// (Hess et al. 2016, Sec. V-B/C, Algorithms 2-3; Cartographer's FastCorrelativeScanMatcher2D).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/slam/graph/probability_grid.hpp"
#include "core/slam/graph/range_data.hpp"
#include "core/slam/graph/scan_matching.hpp"

namespace mwf::slam::graph {

// Level h holds, for every cell (ix, iy), the maximum of the grid's 8-bit values over cells
// [ix, ix + 2^h) × [iy, iy + 2^h); values are 255·(P - min_p)/(max_p - min_p), unknown = 0.
class PrecomputationGridStack {
 public:
  PrecomputationGridStack(const ProbabilityGrid& grid, int depth);
  int depth() const { return static_cast<int>(levels_.size()); }
  // Value of level `level` at cell (ix, iy) of the source grid's indexing; 0 outside.
  std::uint8_t Get(int level, int ix, int iy) const {
    const Level& l = levels_[level];
    const int x = ix + l.offset, y = iy + l.offset;
    if (x < 0 || y < 0 || x >= l.width || y >= l.height) return 0;
    return l.cells[static_cast<std::size_t>(y) * l.width + x];
  }
  // Index of the source-grid cell holding `p`.
  Eigen::Vector2i CellIndex(const Eigen::Vector2d& p) const;
  double resolution() const { return resolution_; }
  // Converts a mean 8-bit value in [0, 1] back to a probability.
  double ToProbability(double normalised) const { return min_p_ + normalised * (max_p_ - min_p_); }
  int width() const { return width_; }
  int height() const { return height_; }
  // Bytes held by the levels' cells.
  std::size_t MemoryBytes() const {
    std::size_t n = 0;
    for (const Level& l : levels_) n += l.cells.size();
    return n;
  }

 private:
  struct Level {
    int offset = 0, width = 0, height = 0;
    std::vector<std::uint8_t> cells;
  };
  std::vector<Level> levels_;
  Eigen::Vector2d origin_;
  double resolution_, min_p_, max_p_;
  int width_, height_;
};

// Window of a search around an initial pose.
struct SearchWindow {
  double linear_m = 7.0;
  double angular_rad = 0.5236;
};

// Best pose (base in the grid frame) over translations in cell steps within ±linear_m of `initial`
// and rotations in AngularSearchStep steps within ±angular_rad, scored as the mean probability of the
// points' cells (level 0); nullopt when no pose reaches min_score. Ties go to the candidate found first.
std::optional<MatchResult> BranchAndBoundMatch(const PrecomputationGridStack& stack, const PointCloud& points,
                                               const Pose2& initial, const SearchWindow& window, double min_score);

// The same search by scoring every candidate at level 0 (for tests and benchmarks).
std::optional<MatchResult> ExhaustiveMatch(const PrecomputationGridStack& stack, const PointCloud& points,
                                           const Pose2& initial, const SearchWindow& window, double min_score);

}  // namespace mwf::slam::graph
