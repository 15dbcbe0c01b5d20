#include "core/slam/rbpf/gaussian_proposal.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::slam::rbpf {

GaussianProposal FitGaussianProposal(const ScanMatcher& matcher, const grid::LogOddsGrid& map, const MatchBeams& beams,
                                     const Pose2& laser_on_base, const Pose2& mode, const MotionPrior& prior,
                                     const ProposalSteps& steps) {
  constexpr int kPoses = 7;
  const double a = steps.xy_m, b = steps.theta_rad;
  const std::array<std::array<double, 3>, kPoses> offsets{
      {{0, 0, 0}, {a, 0, 0}, {-a, 0, 0}, {0, a, 0}, {0, -a, 0}, {0, 0, b}, {0, 0, -b}}};
  // log τ(x_j) = log p(z | m, x_j) + log p(x_j | x_{t−1}, u).
  std::array<double, kPoses> log_tau{};
  for (int j = 0; j < kPoses; ++j) {
    const auto& o = offsets[static_cast<std::size_t>(j)];
    const Pose2 x{mode.x + o[0], mode.y + o[1], WrapAngle(mode.theta + o[2])};
    log_tau[static_cast<std::size_t>(j)] =
        matcher.LogLikelihood(map, x * laser_on_base, beams) +
        MotionLogDensity(prior.from, prior.delta, x, prior.noise, prior.extra_sigma_xy_m, prior.extra_sigma_theta_rad);
  }
  const double top = *std::max_element(log_tau.begin(), log_tau.end());
  std::array<double, kPoses> w{};
  double sum = 0.0;
  std::array<double, 3> mean{0, 0, 0};
  for (std::size_t j = 0; j < kPoses; ++j) {
    w[j] = std::exp(log_tau[j] - top);
    sum += w[j];
    for (std::size_t k = 0; k < 3; ++k) mean[k] += w[j] * offsets[j][k];
  }
  GaussianProposal g;
  for (std::size_t k = 0; k < 3; ++k) {
    mean[k] /= sum;
    double var = 0.0;
    for (std::size_t j = 0; j < kPoses; ++j) var += w[j] * (offsets[j][k] - mean[k]) * (offsets[j][k] - mean[k]);
    g.stddev[k] = std::sqrt(var / sum);
  }
  g.mean = Pose2{mode.x + mean[0], mode.y + mean[1], WrapAngle(mode.theta + mean[2])};
  g.log_eta = top + std::log(sum);
  return g;
}

Pose2 DrawFrom(const GaussianProposal& g, const std::array<double, 3>& z) {
  return Pose2{g.mean.x + g.stddev[0] * z[0], g.mean.y + g.stddev[1] * z[1],
               WrapAngle(g.mean.theta + g.stddev[2] * z[2])};
}

}  // namespace mwf::slam::rbpf
