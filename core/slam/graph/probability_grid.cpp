#include "core/slam/graph/probability_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mwf::slam::graph {

ProbabilityGrid::ProbabilityGrid(double resolution_m, double min_probability, double max_probability)
    : resolution_m_(resolution_m), min_p_(min_probability), max_p_(max_probability) {
  if (!(resolution_m > 0) || !(min_probability > 0) || !(max_probability < 1) || !(min_probability < max_probability)) {
    throw std::invalid_argument("ProbabilityGrid: need resolution > 0 and 0 < min_probability < max_probability < 1");
  }
}

Eigen::Vector2i ProbabilityGrid::CellIndex(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_m_)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_m_))};
}

Eigen::Vector2d ProbabilityGrid::CellCenter(int ix, int iy) const {
  return {origin_.x() + (ix + 0.5) * resolution_m_, origin_.y() + (iy + 0.5) * resolution_m_};
}

void ProbabilityGrid::GrowToInclude(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2i a = CellIndex(lo), b = CellIndex(hi);
  if (width_ > 0 && a.x() >= 0 && a.y() >= 0 && b.x() < width_ && b.y() < height_) return;
  // New bounds: the union, extended by a margin of 2 m (at least 16 cells) on every side that grows.
  const int margin = std::max(16, static_cast<int>(std::ceil(2.0 / resolution_m_)));
  int x0 = 0, y0 = 0, x1 = width_ - 1, y1 = height_ - 1;
  if (width_ == 0) {
    x0 = a.x() - margin, y0 = a.y() - margin, x1 = b.x() + margin, y1 = b.y() + margin;
  } else {
    if (a.x() < x0) x0 = a.x() - margin;
    if (a.y() < y0) y0 = a.y() - margin;
    if (b.x() > x1) x1 = b.x() + margin;
    if (b.y() > y1) y1 = b.y() + margin;
  }
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<std::uint16_t> cells(static_cast<std::size_t>(w) * h, kUnknown);
  for (int iy = 0; iy < height_; ++iy) {
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(Index(0, iy)), width_,
                cells.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(iy - y0) * w - x0));
  }
  origin_ += Eigen::Vector2d(x0, y0) * resolution_m_;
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
