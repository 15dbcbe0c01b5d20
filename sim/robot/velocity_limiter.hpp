// The base controller's command handling: clamps Twist commands to the speed limits, ramps the
// applied velocity within the acceleration limits and stops the base when commands time out.
#pragma once

#include "core/types/motion.hpp"
#include "sim/robot/robot_config.hpp"

namespace mwf::sim {

class VelocityLimiter {
 public:
  explicit VelocityLimiter(const RobotConfig& config) : config_(config) {}

  // Records `cmd` received at now_s (vy is dropped on a differential base).
  void Command(const Twist& cmd, double now_s);
  // Advances the applied velocity by dt_s towards the last command (or zero once it is older than
  // command_timeout_s) and returns it; acceleration limits hold for the translation vector and yaw.
  Twist Update(double now_s, double dt_s);
  // The velocity applied since the last Update.
  const Twist& applied() const { return applied_; }
  // The last command after clamping to the speed limits (zero before any command).
  const Twist& target() const { return target_; }

 private:
  RobotConfig config_;
  Twist target_;
  Twist applied_;
  double last_command_s_ = 0.0;
  bool has_command_ = false;
};

}  // namespace mwf::sim
