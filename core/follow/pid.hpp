// PID controller with derivative on measurement and conditional-integration anti-windup
// (paper II-C: PID on the distance error for linear velocity, on the bearing for angular velocity).
#pragma once

namespace mwf::follow {

struct PidGains {
  double kp = 1.0;
  double ki = 0.0;
  double kd = 0.0;
  double output_min = -1.0;  // output saturation (the controlled velocity's limits)
  double output_max = 1.0;
  double integral_limit = 1.0;  // |ki · ∫e dt| never exceeds this (extra windup bound)
  bool operator==(const PidGains&) const = default;
};

class Pid {
 public:
  explicit Pid(PidGains g = {}) : g_(g) {}
  // One control step: error = setpoint − measurement. The derivative acts on the measurement so a
  // setpoint jump gives no kick; the integral only grows while the output is not saturated in the
  // error's direction. dt_s ≤ 0 returns the last output unchanged.
  double Update(double error, double measurement, double dt_s);
  void Reset();
  double integral() const { return integral_; }

 private:
  PidGains g_;
  double integral_ = 0.0;
  double last_measurement_ = 0.0;
  bool has_last_ = false;
  double last_output_ = 0.0;
};

}  // namespace mwf::follow
