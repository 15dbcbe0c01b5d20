#include "core/slam/graph/probability_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mwf::slam::graph {

ProbabilityGrid::ProbabilityGrid(double resolution_m, double min_probability, double max_probability,
                                 const GridLimits& limits)
    : resolution_m_(resolution_m), min_p_(min_probability), max_p_(max_probability), limits_(limits) {
  if (!(resolution_m > 0) || !(min_probability > 0) || !(max_probability < 1) || !(min_probability < max_probability)) {
    throw std::invalid_argument("ProbabilityGrid: need resolution > 0 and 0 < min_probability < max_probability < 1");
  }
}

namespace {

// floor(v) as an int clamped to ±ProbabilityGrid::kMaxCellIndex (NaN to the lower end).
int ClampedFloor(double v) {
  constexpr double kMax = ProbabilityGrid::kMaxCellIndex;
  const double f = std::floor(v);
  if (f >= -kMax && f <= kMax) return static_cast<int>(f);
  return f > 0 ? ProbabilityGrid::kMaxCellIndex : -ProbabilityGrid::kMaxCellIndex;
}

}  // namespace

Eigen::Vector2i ProbabilityGrid::CellIndex(const Eigen::Vector2d& p) const {
  return {ClampedFloor((p.x() - origin_.x()) / resolution_m_), ClampedFloor((p.y() - origin_.y()) / resolution_m_)};
}

Eigen::Vector2d ProbabilityGrid::CellCenter(int ix, int iy) const {
  return {origin_.x() + (ix + 0.5) * resolution_m_, origin_.y() + (iy + 0.5) * resolution_m_};
}

void ProbabilityGrid::GrowToInclude(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  if (!lo.allFinite() || !hi.allFinite()) {
    std::ostringstream e;
    e << "probability grid: cannot grow to include a non-finite point (" << lo.transpose() << ") .. ("
      << hi.transpose() << "); a pose or range is not finite";
    throw GridMemoryError(e.str());
  }
  // Cell bounds in floating point first, so a far point cannot overflow an int before the checks.
  const double ax = std::floor((lo.x() - origin_.x()) / resolution_m_);
  const double ay = std::floor((lo.y() - origin_.y()) / resolution_m_);
  const double bx = std::floor((hi.x() - origin_.x()) / resolution_m_);
  const double by = std::floor((hi.y() - origin_.y()) / resolution_m_);
  if (width_ > 0 && ax >= 0 && ay >= 0 && bx < width_ && by < height_) return;
  // New bounds: the union, extended by a margin of 2 m (at least 16 cells) on every side that grows.
  const int margin = std::max(16, static_cast<int>(std::ceil(2.0 / resolution_m_)));
  double x0 = 0, y0 = 0, x1 = width_ - 1, y1 = height_ - 1;
  if (width_ == 0) {
    x0 = ax - margin, y0 = ay - margin, x1 = bx + margin, y1 = by + margin;
  } else {
    if (ax < x0) x0 = ax - margin;
    if (ay < y0) y0 = ay - margin;
    if (bx > x1) x1 = bx + margin;
    if (by > y1) y1 = by + margin;
  }
  const double cells_x = x1 - x0 + 1, cells_y = y1 - y0 + 1;
  const double extent_m = std::max(cells_x, cells_y) * resolution_m_;
  if (extent_m > limits_.max_extent_m) {
    std::ostringstream e;
    e << "probability grid would grow to " << extent_m << " m across to include (" << lo.transpose() << ") .. ("
      << hi.transpose() << "), beyond submaps.max_extent_m = " << limits_.max_extent_m
      << " m; a pose or range is implausible, or raise the bound";
    throw GridMemoryError(e.str());
  }
  const double mb = cells_x * cells_y * static_cast<double>(sizeof(std::uint16_t)) / 1048576.0;
  if (mb > limits_.max_memory_mb || std::max(std::abs(x0), std::abs(x1)) > kMaxCellIndex ||
      std::max(std::abs(y0), std::abs(y1)) > kMaxCellIndex) {
    std::ostringstream e;
    e << "probability grid would grow to " << cells_x << " x " << cells_y << " cells of " << resolution_m_ << " m ("
      << mb << " MB), beyond submaps.max_grid_memory_mb = " << limits_.max_memory_mb
      << " MB; raise it or use a coarser resolution";
    throw GridMemoryError(e.str());
  }
  const auto ix0 = static_cast<int>(x0), iy0 = static_cast<int>(y0);
  const int w = static_cast<int>(cells_x), h = static_cast<int>(cells_y);
  std::vector<std::uint16_t> cells(static_cast<std::size_t>(w) * h, kUnknown);
  for (int iy = 0; iy < height_; ++iy) {
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(Index(0, iy)), width_,
                cells.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(iy - iy0) * w - ix0));
  }
  origin_ += Eigen::Vector2d(ix0, iy0) * resolution_m_;
  width_ = w;
  height_ = h;
  cells_ = std::move(cells);
  // Grid indices changed; pending markers would point at wrong cells (callers grow before updating).
  if (!updated_.empty()) throw std::logic_error("ProbabilityGrid: grown during an update");
}

std::uint16_t ProbabilityGrid::ProbabilityToValue(double p) const {
  const double c = std::clamp(p, min_p_, max_p_);
  return static_cast<std::uint16_t>(1 + std::lround((c - min_p_) / (max_p_ - min_p_) * (kMaxValue - 1)));
}

UpdateTable ProbabilityGrid::ComputeUpdateTable(double odds) const {
  UpdateTable table(kUpdateMarker);
  table[kUnknown] = static_cast<std::uint16_t>(ProbabilityToValue(odds / (1.0 + odds)) + kUpdateMarker);
  for (int v = 1; v <= kMaxValue; ++v) {
    const double o = odds * Odds(ValueToProbability(static_cast<std::uint16_t>(v)));
    table[v] = static_cast<std::uint16_t>(ProbabilityToValue(o / (1.0 + o)) + kUpdateMarker);
  }
  return table;
}

void ProbabilityGrid::FinishUpdate() {
  for (const std::size_t i : updated_) cells_[i] = static_cast<std::uint16_t>(cells_[i] - kUpdateMarker);
  updated_.clear();
}

}  // namespace mwf::slam::graph
