#include "core/follow/pid.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::follow {

double Pid::Update(double error, double measurement, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(error) || !std::isfinite(measurement)) return last_output_;
  const double d_meas = has_last_ ? (measurement - last_measurement_) / dt_s : 0.0;
  last_measurement_ = measurement;
  has_last_ = true;
  const double p = g_.kp * error;
  const double d = -g_.kd * d_meas;
  const double unsat_prev = p + g_.ki * integral_ + d;
  // Conditional integration: do not integrate further into saturation.
  const bool saturated_hi = unsat_prev >= g_.output_max && error > 0.0;
  const bool saturated_lo = unsat_prev <= g_.output_min && error < 0.0;
  if (!saturated_hi && !saturated_lo && g_.ki != 0.0) {
    integral_ += error * dt_s;
    const double bound = g_.integral_limit / std::abs(g_.ki);
    integral_ = std::clamp(integral_, -bound, bound);
  }
  last_output_ = std::clamp(p + g_.ki * integral_ + d, g_.output_min, g_.output_max);
  return last_output_;
}

void Pid::Reset() {
  integral_ = 0.0;
  has_last_ = false;
  last_output_ = 0.0;
}

}  // namespace mwf::follow
