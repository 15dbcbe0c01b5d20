#include "core/slam/graph/pose_graph_optimizer.hpp"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace mwf::slam::graph {
namespace {

template <class T>
T NormalizeAngle(const T& a) {
  using std::floor;
  const T two_pi(2.0 * M_PI);
  return a - two_pi * floor((a + T(M_PI)) / two_pi);
}

struct RelativePoseCost {
  Pose2 z;
  double wt, wr;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::cos, std::sin;
    const T c = cos(a[2]), s = sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    r[0] = wt * (c * dx + s * dy - z.x);
    r[1] = wt * (-s * dx + c * dy - z.y);
    r[2] = wr * NormalizeAngle(b[2] - a[2] - z.theta);
    return true;
  }
};

}  // namespace

OptimizerSummary OptimizePoses(std::vector<Pose2>& poses, const std::vector<PoseConstraint>& constraints, int fixed,
                               int max_num_iterations, double huber_scale) {
  OptimizerSummary out;
  if (poses.empty()) return out;
  const int n = static_cast<int>(poses.size());
  std::vector<std::array<double, 3>> params(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) params[i] = {poses[i].x, poses[i].y, poses[i].theta};
  ceres::Problem problem;
  for (const PoseConstraint& c : constraints) {
    if (c.from < 0 || c.to < 0 || c.from >= n || c.to >= n || c.from == c.to) {
      throw std::out_of_range("OptimizePoses: constraint names a missing pose");
    }
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseCost, 3, 3, 3>(
        new RelativePoseCost{c.relative, c.translation_weight, c.rotation_weight});
    problem.AddResidualBlock(cost, c.robust ? new ceres::HuberLoss(huber_scale) : nullptr, params[c.from].data(),
                             params[c.to].data());
  }
  if (fixed >= 0 && fixed < n && problem.HasParameterBlock(params[fixed].data())) {
    problem.SetParameterBlockConstant(params[fixed].data());
  }
  if (problem.NumResidualBlocks() == 0) return out;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_num_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& p = params[i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) poses[i] = {p[0], p[1], WrapAngle(p[2])};
  }
  return out;
}

}  // namespace mwf::slam::graph
