// The simulated robot base: a Dingo body in the physics world driven by velocity commands.
#pragma once

#include "core/types/motion.hpp"
#include "core/types/pose2.hpp"
#include "sim/physics/physics_world.hpp"
#include "sim/robot/robot_config.hpp"
#include "sim/robot/velocity_limiter.hpp"

namespace mwf::sim {

class Robot {
 public:
  // Adds the robot body to `world` at `start` (world frame).
  Robot(PhysicsWorld& world, const RobotConfig& config, const Pose2& start);

  // A Twist command (base frame) received at now_s.
  void Command(const Twist& cmd, double now_s) { limiter_.Command(cmd, now_s); }
  // Before a physics step of dt_s starting at now_s: sets the body velocity the controller applies.
  void ApplyControl(double now_s, double dt_s);

  // True pose of the base frame in the world.
  Pose2 pose() const;
  // True velocity in the base frame (after collisions).
  Twist velocity() const;
  const RobotConfig& config() const { return config_; }
  const VelocityLimiter& limiter() const { return limiter_; }

 private:
  RobotConfig config_;
  VelocityLimiter limiter_;
  b2Body* body_;
};

}  // namespace mwf::sim
