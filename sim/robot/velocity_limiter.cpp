#include "sim/robot/velocity_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::sim {

void VelocityLimiter::Command(const Twist& cmd, double now_s) {
  Twist t = cmd;
  if (!config_.holonomic()) t.vy = 0.0;
  if (!std::isfinite(t.vx)) t.vx = 0.0;
  if (!std::isfinite(t.vy)) t.vy = 0.0;
  if (!std::isfinite(t.wz)) t.wz = 0.0;
  const double speed = std::hypot(t.vx, t.vy);
  if (speed > config_.max_speed_mps) {
    const double k = config_.max_speed_mps / speed;
    t.vx *= k;
    t.vy *= k;
  }
  t.wz = std::clamp(t.wz, -config_.max_yaw_rate_rps, config_.max_yaw_rate_rps);
  target_ = t;
  last_command_s_ = now_s;
  has_command_ = true;
}

Twist VelocityLimiter::Update(double now_s, double dt_s) {
  const bool live = has_command_ && now_s - last_command_s_ <= config_.command_timeout_s + 1e-9;
  const Twist goal = live ? target_ : Twist{};
  // Translation: move the velocity vector towards the goal by at most max_accel·dt.
  const double dvx = goal.vx - applied_.vx, dvy = goal.vy - applied_.vy;
  const double dv = std::hypot(dvx, dvy);
  const double max_dv = config_.max_accel_mps2 * dt_s;
  if (dv <= max_dv) {
    applied_.vx = goal.vx;
    applied_.vy = goal.vy;
  } else {
    applied_.vx += dvx * (max_dv / dv);
    applied_.vy += dvy * (max_dv / dv);
  }
  // Yaw rate: the same with max_yaw_accel.
  const double max_dw = config_.max_yaw_accel_rps2 * dt_s;
  applied_.wz += std::clamp(goal.wz - applied_.wz, -max_dw, max_dw);
  return applied_;
}

}  // namespace mwf::sim
