#include "agents/gait.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::agents {
namespace {
constexpr double kStandTolerance_m = 0.005;  // a leg this close to its standing spot counts as there

// Smooth 0..1 progress of a swing (zero velocity at lift-off and touch-down).
double Ease(double t) { return 0.5 * (1.0 - std::cos(M_PI * std::clamp(t, 0.0, 1.0))); }
}  // namespace

double StepFrequencyHz(const GaitParams& p, double speed_mps) {
  const double v = std::max(0.0, speed_mps);
  return p.cadence_factor * std::max(p.min_step_hz, std::sqrt(v) / p.step_length_at_1mps_m);
}

Gait::Gait(const GaitParams& params, const Eigen::Vector2d& body, double heading_rad)
    : params_(params), swing_(params.first_swing_leg == 1 ? 1 : 0) {
  for (int i = 0; i < 2; ++i) {
    foot_[i] = StandSpot(i, body, heading_rad);
    legs_[i].center = foot_[i];
    legs_[i].velocity.setZero();
    legs_[i].radius_m = params_.leg_radius_m;
  }
}

Eigen::Vector2d Gait::StandSpot(int leg, const Eigen::Vector2d& body, double heading_rad) const {
  const Eigen::Vector2d left(-std::sin(heading_rad), std::cos(heading_rad));
  return body + (leg == 0 ? 0.5 : -0.5) * params_.hip_width_m * left;
}

void Gait::Step(double dt_s, const Eigen::Vector2d& body, double heading_rad, double speed_mps) {
  if (dt_s <= 0.0) return;
  const std::array<Eigen::Vector2d, 2> before = foot_;
  const bool moving = speed_mps > 1e-3;
  const auto at_spots = [&] {
    return (foot_[0] - StandSpot(0, body, heading_rad)).norm() < kStandTolerance_m &&
           (foot_[1] - StandSpot(1, body, heading_rad)).norm() < kStandTolerance_m;
  };
  if (!stepping_ && (moving || !at_spots())) {
    stepping_ = true;
    phase_ = 0.0;
    lift_ = foot_[swing_];
  }
  if (stepping_) {
    const double f = StepFrequencyHz(params_, speed_mps);
    phase_ += f * dt_s;
    // The swing leg lands half a step ahead of the body (beside it when stopping).
    const Eigen::Vector2d ahead(std::cos(heading_rad), std::sin(heading_rad));
    const double step_m = moving ? speed_mps / f : 0.0;
    const Eigen::Vector2d target = StandSpot(swing_, body, heading_rad) + 0.5 * step_m * ahead;
    if (phase_ >= 1.0) {
      foot_[swing_] = target;
      ++steps_;
      swing_ = 1 - swing_;
      lift_ = foot_[swing_];
      phase_ = 0.0;
      if (!moving && at_spots()) stepping_ = false;
    } else {
      foot_[swing_] = lift_ + (target - lift_) * Ease(phase_);
    }
  }
  for (int i = 0; i < 2; ++i) {
    legs_[i].center = foot_[i];
    legs_[i].velocity = (foot_[i] - before[i]) / dt_s;
  }
}

}  // namespace mwf::agents
