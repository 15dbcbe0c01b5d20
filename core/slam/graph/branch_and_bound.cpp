#include "core/slam/graph/branch_and_bound.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::slam::graph {

PrecomputationGridStack::PrecomputationGridStack(const ProbabilityGrid& grid, int depth)
    : origin_(grid.origin()),
      resolution_(grid.resolution()),
      min_p_(grid.min_probability()),
      max_p_(grid.max_probability()),
      width_(grid.width()),
      height_(grid.height()) {
  Level base;
  base.width = width_;
  base.height = height_;
  base.cells.resize(static_cast<std::size_t>(width_) * height_);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const std::uint16_t v = grid.Value(ix, iy);
      base.cells[static_cast<std::size_t>(iy) * width_ + ix] =
          v == ProbabilityGrid::kUnknown ? 0
                                         : static_cast<std::uint8_t>(std::lround(255.0 * (v - 1) / (ProbabilityGrid::kMaxValue - 1)));
    }
  }
  levels_.push_back(std::move(base));
  // Level h from level h-1 by doubling: max of the four level-(h-1) windows it is made of.
  for (int h = 1; h < depth; ++h) {
    const int half = 1 << (h - 1);
    Level l;
    l.offset = (1 << h) - 1;
    l.width = width_ + l.offset;
    l.height = height_ + l.offset;
    l.cells.resize(static_cast<std::size_t>(l.width) * l.height);
    for (int y = 0; y < l.height; ++y) {
      for (int x = 0; x < l.width; ++x) {
        const int ix = x - l.offset, iy = y - l.offset;
        const std::uint8_t m = std::max({Get(h - 1, ix, iy), Get(h - 1, ix + half, iy), Get(h - 1, ix, iy + half),
                                         Get(h - 1, ix + half, iy + half)});
        l.cells[static_cast<std::size_t>(y) * l.width + x] = m;
      }
    }
    levels_.push_back(std::move(l));
  }
}

Eigen::Vector2i PrecomputationGridStack::CellIndex(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_))};
}

namespace {

struct Candidate {
  int scan = 0;  // rotation index
  int x = 0, y = 0;  // offset in cells
  std::int64_t score = 0;  // sum of level values
};

// The points rotated by each search angle about the initial pose, as source-grid cells.
struct DiscreteScans {
  std::vector<std::vector<Eigen::Vector2i>> cells;
  std::vector<double> angles;
  int linear_cells = 0;
};

DiscreteScans Discretize(const PrecomputationGridStack& stack, const PointCloud& points, const Pose2& initial,
                         const SearchWindow& window) {
  DiscreteScans d;
  const double step = AngularSearchStep(points, stack.resolution());
  const int num = static_cast<int>(std::ceil(window.angular_rad / step));
  // A full-turn search must not visit the same heading twice.
  const int limit = window.angular_rad >= M_PI ? static_cast<int>(std::floor(M_PI / step)) : num;
  d.linear_cells = static_cast<int>(std::ceil(window.linear_m / stack.resolution()));
  for (int a = -std::min(num, limit); a <= std::min(num, limit); ++a) {
    if (window.angular_rad >= M_PI && a * step > M_PI - 1e-12) continue;
    const Pose2 rotated{initial.x, initial.y, initial.theta + a * step};
    std::vector<Eigen::Vector2i> cells;
    cells.reserve(points.size());
    const Pose2::PointMap map = rotated.Mapping();
    for (const Eigen::Vector2d& p : points) cells.push_back(stack.CellIndex(map(p)));
    d.cells.push_back(std::move(cells));
    d.angles.push_back(a * step);
  }
  return d;
}

std::int64_t Score(const PrecomputationGridStack& stack, int level, const std::vector<Eigen::Vector2i>& cells, int x,
                   int y) {
  std::int64_t sum = 0;
  for (const Eigen::Vector2i& c : cells) sum += stack.Get(level, c.x() + x, c.y() + y);
  return sum;
}

void SortDescending(std::vector<Candidate>& c) {
  std::stable_sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
}

Candidate BranchAndBound(const PrecomputationGridStack& stack, const DiscreteScans& d, std::vector<Candidate>& candidates,
                         int level, std::int64_t min_score) {
  if (level == 0) return candidates.front();
  Candidate best;
  best.score = min_score;
  best.scan = -1;
  const int half = 1 << (level - 1);
  for (const Candidate& c : candidates) {
    if (c.score <= best.score) break;
    std::vector<Candidate> children;
    children.reserve(4);
    for (int ax = 0; ax < 2; ++ax) {
      const int x = c.x + ax * half;
      if (x > d.linear_cells) break;
      for (int ay = 0; ay < 2; ++ay) {
        const int y = c.y + ay * half;
        if (y > d.linear_cells) break;
        children.push_back({c.scan, x, y, Score(stack, level - 1, d.cells[c.scan], x, y)});
      }
    }
    SortDescending(children);
    const Candidate r = BranchAndBound(stack, d, children, level - 1, best.score);
    if (r.scan >= 0 && r.score > best.score) best = r;
  }
  return best;
}

std::int64_t MinScoreUnits(double min_score, const PrecomputationGridStack& stack, std::size_t n) {
  // score > units·… exactly when the mean probability ≥ min_score: compare sums of 8-bit values.
  const double normalised = (min_score - stack.ToProbability(0.0)) / (stack.ToProbability(1.0) - stack.ToProbability(0.0));
  return static_cast<std::int64_t>(std::ceil(std::max(0.0, normalised) * 255.0 * static_cast<double>(n))) - 1;
}

std::optional<MatchResult> ToResult(const PrecomputationGridStack& stack, const DiscreteScans& d, const Pose2& initial,
                                    const Candidate& c, std::size_t n) {
  if (c.scan < 0) return std::nullopt;
  const double res = stack.resolution();
  return MatchResult{Pose2{initial.x + c.x * res, initial.y + c.y * res, WrapAngle(initial.theta + d.angles[c.scan])},
                     stack.ToProbability(static_cast<double>(c.score) / (255.0 * static_cast<double>(n)))};
}

}  // namespace

std::optional<MatchResult> BranchAndBoundMatch(const PrecomputationGridStack& stack, const PointCloud& points,
                                               const Pose2& initial, const SearchWindow& window, double min_score) {
  if (points.empty()) return std::nullopt;
  const DiscreteScans d = Discretize(stack, points, initial, window);
  const int top = stack.depth() - 1;
  const int step = 1 << top;
  std::vector<Candidate> candidates;
  for (int s = 0; s < static_cast<int>(d.cells.size()); ++s) {
    for (int x = -d.linear_cells; x <= d.linear_cells; x += step) {
      for (int y = -d.linear_cells; y <= d.linear_cells; y += step) {
        candidates.push_back({s, x, y, Score(stack, top, d.cells[s], x, y)});
      }
    }
  }
  SortDescending(candidates);
  const std::int64_t min_units = MinScoreUnits(min_score, stack, points.size());
  Candidate best = BranchAndBound(stack, d, candidates, top, min_units);
  if (best.score <= min_units) best.scan = -1;
  return ToResult(stack, d, initial, best, points.size());
}

std::optional<MatchResult> ExhaustiveMatch(const PrecomputationGridStack& stack, const PointCloud& points,
                                           const Pose2& initial, const SearchWindow& window, double min_score) {
  if (points.empty()) return std::nullopt;
  const DiscreteScans d = Discretize(stack, points, initial, window);
  Candidate best;
  best.scan = -1;
  best.score = MinScoreUnits(min_score, stack, points.size());
  for (int s = 0; s < static_cast<int>(d.cells.size()); ++s) {
    for (int x = -d.linear_cells; x <= d.linear_cells; ++x) {
      for (int y = -d.linear_cells; y <= d.linear_cells; ++y) {
        const std::int64_t score = Score(stack, 0, d.cells[s], x, y);
        if (score > best.score) best = {s, x, y, score};
      }
    }
  }
  return ToResult(stack, d, initial, best, points.size());
}

}  // namespace mwf::slam::graph
