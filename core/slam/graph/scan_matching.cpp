#include "core/slam/graph/scan_matching.hpp"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace mwf::slam::graph {
namespace {

// The grid as a function of (row = y cell, col = x cell) for ceres::BiCubicInterpolator: the
// correspondence cost 1 - P, with unknown and outside cells at the maximum cost.
struct CostGrid {
  enum { DATA_DIMENSION = 1 };
  const ProbabilityGrid* grid;
  void GetValue(int row, int col, double* f) const { *f = 1.0 - grid->Probability(col, row); }
};

// `v` limited to [lo, hi] (NaN to lo). Past the grid's border plus the interpolator's 2-cell
// support every sample reads the same outside value, so the limit changes no cost or gradient; it
// keeps the interpolator's int cell index from overflowing for a far (or non-finite) pose.
template <class T>
T ClampCellCoordinate(const T& v, double lo, double hi) {
  if (v >= T(lo) && v <= T(hi)) return v;
  return T(v > T(hi) ? hi : lo);
}

struct OccupiedSpaceCost {
  OccupiedSpaceCost(const ProbabilityGrid& grid, const PointCloud& points, double weight)
      : adapter{&grid}, interpolator(adapter), points_(points), weight_(weight) {}
  template <class T>
  bool operator()(const T* pose, T* residual) const {
    using std::cos, std::sin;
    const T c = cos(pose[2]), s = sin(pose[2]);
    const double inv = 1.0 / adapter.grid->resolution();
    const double ox = adapter.grid->origin().x(), oy = adapter.grid->origin().y();
    constexpr double kOutside = 3.0;  // cells beyond the border where the cost is constant
    const double max_row = adapter.grid->height() + kOutside, max_col = adapter.grid->width() + kOutside;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const T x = c * points_[i].x() - s * points_[i].y() + pose[0];
      const T y = s * points_[i].x() + c * points_[i].y() + pose[1];
      // Cell centres are at integer (row, col): shift by half a cell.
      interpolator.Evaluate(ClampCellCoordinate(T((y - oy) * inv - 0.5), -kOutside, max_row),
                            ClampCellCoordinate(T((x - ox) * inv - 0.5), -kOutside, max_col), &residual[i]);
      residual[i] *= weight_;
    }
    return true;
  }
  CostGrid adapter;
  ceres::BiCubicInterpolator<CostGrid> interpolator;
  const PointCloud& points_;
  double weight_;
};

struct TranslationCost {
  double x, y, weight;
  template <class T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = weight * (pose[0] - x);
    residual[1] = weight * (pose[1] - y);
    return true;
  }
};

struct RotationCost {
  double theta, weight;
  template <class T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = weight * (pose[2] - theta);
    return true;
  }
};

}  // namespace

double ScoreMatch(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& pose) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  const Pose2::PointMap map = pose.Mapping();
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2i c = grid.CellIndex(map(p));
    sum += grid.Probability(c.x(), c.y());
  }
  return sum / static_cast<double>(points.size());
}

double AngularSearchStep(const PointCloud& points, double resolution_m) {
  double max_range = resolution_m;
  for (const Eigen::Vector2d& p : points) max_range = std::max(max_range, p.norm());
  constexpr double kSafetyMargin = 1.0 - 1e-3;
  return kSafetyMargin * std::acos(std::clamp(1.0 - resolution_m * resolution_m / (2.0 * max_range * max_range), -1.0, 1.0));
}

MatchResult RealTimeCorrelativeMatch(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& prediction,
                                     const RealTimeMatcherConfig& config) {
  MatchResult best{prediction, -1.0};
  if (points.empty()) return {prediction, 0.0};
  const double res = grid.resolution();
  const double step = AngularSearchStep(points, res);
  const int num_angles = static_cast<int>(std::ceil(config.angular_search_window_rad / step));
  const int num_linear = static_cast<int>(std::ceil(config.linear_search_window_m / res));
  std::vector<Eigen::Vector2i> cells(points.size());
  // Per-candidate probabilities are read from a table indexed by cell value.
  std::vector<float> prob(ProbabilityGrid::kMaxValue + 1);
  for (int v = 0; v <= ProbabilityGrid::kMaxValue; ++v) {
    prob[v] = static_cast<float>(grid.ValueToProbability(static_cast<std::uint16_t>(v)));
  }
  const double inv_n = 1.0 / static_cast<double>(points.size());
  for (int a = -num_angles; a <= num_angles; ++a) {
    const double delta = a * step;
    const Pose2 rotated{prediction.x, prediction.y, prediction.theta + delta};
    const Pose2::PointMap map = rotated.Mapping();
    for (std::size_t i = 0; i < points.size(); ++i) cells[i] = grid.CellIndex(map(points[i]));
    for (int dx = -num_linear; dx <= num_linear; ++dx) {
      for (int dy = -num_linear; dy <= num_linear; ++dy) {
        double sum = 0.0;
        for (const Eigen::Vector2i& c : cells) sum += prob[grid.Value(c.x() + dx, c.y() + dy)];
        const double cost = config.translation_delta_cost_weight * std::hypot(dx * res, dy * res) +
                            config.rotation_delta_cost_weight * std::abs(delta);
        const double score = sum * inv_n * std::exp(-cost * cost);
        if (score > best.score) best = {Pose2{prediction.x + dx * res, prediction.y + dy * res, WrapAngle(prediction.theta + delta)}, score};
      }
    }
  }
  return best;
}

Pose2 CeresMatch(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& target, const Pose2& initial,
                 const CeresMatcherConfig& config) {
  if (points.empty() || grid.width() == 0) return initial;
  // Keep the heading continuous with the target so the rotation residual never sees a 2π jump.
  double pose[3] = {initial.x, initial.y, target.theta + WrapAngle(initial.theta - target.theta)};
  ceres::Problem problem;
  auto* occupied = new ceres::AutoDiffCostFunction<OccupiedSpaceCost, ceres::DYNAMIC, 3>(
      new OccupiedSpaceCost(grid, points, config.occupied_space_weight / std::sqrt(static_cast<double>(points.size()))),
      static_cast<int>(points.size()));
  problem.AddResidualBlock(occupied, nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TranslationCost, 2, 3>(
                               new TranslationCost{target.x, target.y, config.translation_weight}),
                           nullptr, pose);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<RotationCost, 1, 3>(new RotationCost{target.theta, config.rotation_weight}),
      nullptr, pose);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config.max_num_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!std::isfinite(pose[0]) || !std::isfinite(pose[1]) || !std::isfinite(pose[2])) return initial;
  return {pose[0], pose[1], WrapAngle(pose[2])};
}

}  // namespace mwf::slam::graph
