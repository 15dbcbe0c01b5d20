// Two-leg gait of a walking person, as a 2D laser at shin height sees it. Legs alternate stance
// (foot still) and swing (foot moves at about twice body speed, eased in and out); a step lasts
// 1 / step frequency, and step length = speed / step frequency. Step frequency follows the usual
// speed-cadence relation in which step length and cadence each grow roughly with sqrt(speed)
// (Grieve & Gear 1966; Dean 1965): f = sqrt(v / 1 m/s) / step_length_at_1mps_m, at least
// min_step_hz, so ~1.6 steps/s at 1 m/s. A stopping person finishes with closing steps until
// both legs stand still side by side, hip_width_m apart.
#pragma once

#include <Eigen/Core>
#include <array>

#include "agents/person_state.hpp"

namespace mwf::agents {

struct GaitParams {
  double leg_radius_m = 0.06;
  double hip_width_m = 0.2;              // lateral distance between leg centres
  double step_length_at_1mps_m = 0.62;   // step length at 1 m/s (scales with sqrt(v))
  double min_step_hz = 1.0;              // slowest stepping while moving or closing the stance
  double cadence_factor = 1.0;           // per-person variation (multiplies the step frequency)
  int first_swing_leg = 0;               // 0 = left leg swings first
};

// Step frequency (steps/s) at walking speed v for the given parameters.
double StepFrequencyHz(const GaitParams& p, double speed_mps);

class Gait {
 public:
  Gait() = default;
  // Both legs standing side by side around `body` facing heading_rad.
  Gait(const GaitParams& params, const Eigen::Vector2d& body, double heading_rad);

  // Advances the legs by dt_s given the body's new position, heading and speed (after the step).
  void Step(double dt_s, const Eigen::Vector2d& body, double heading_rad, double speed_mps);

  const std::array<LegState, 2>& Legs() const { return legs_; }
  // True while a leg is in swing (walking or closing the stance).
  bool Stepping() const { return stepping_; }
  // Number of steps completed so far.
  long Steps() const { return steps_; }
  const GaitParams& params() const { return params_; }

 private:
  Eigen::Vector2d StandSpot(int leg, const Eigen::Vector2d& body, double heading_rad) const;
  GaitParams params_;
  std::array<LegState, 2> legs_;
  std::array<Eigen::Vector2d, 2> foot_;   // current leg centres
  Eigen::Vector2d lift_ = Eigen::Vector2d::Zero();  // swing leg's position at lift-off
  int swing_ = 0;          // which leg swings now
  double phase_ = 0.0;     // 0..1 through the current step
  bool stepping_ = false;
  long steps_ = 0;
};

}  // namespace mwf::agents
