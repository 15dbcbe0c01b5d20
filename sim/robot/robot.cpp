#include "sim/robot/robot.hpp"

#include <cmath>

namespace mwf::sim {

Robot::Robot(PhysicsWorld& world, const RobotConfig& config, const Pose2& start)
    : config_(config), limiter_(config), body_(world.AddRobot(config.length_m, config.width_m, config.mass_kg, start)) {}

void Robot::ApplyControl(double now_s, double dt_s) {
  const Twist v = limiter_.Update(now_s, dt_s);
  const double th = body_->GetAngle();
  const double c = std::cos(th), s = std::sin(th);
  body_->SetLinearVelocity(b2Vec2(static_cast<float>(c * v.vx - s * v.vy), static_cast<float>(s * v.vx + c * v.vy)));
  body_->SetAngularVelocity(static_cast<float>(v.wz));
}

Pose2 Robot::pose() const {
  const b2Vec2 p = body_->GetPosition();
  return {p.x, p.y, WrapAngle(body_->GetAngle())};
}

Twist Robot::velocity() const {
  const b2Vec2 v = body_->GetLinearVelocity();
  const double th = body_->GetAngle();
  const double c = std::cos(th), s = std::sin(th);
  return {c * v.x + s * v.y, -s * v.x + c * v.y, body_->GetAngularVelocity()};
}

}  // namespace mwf::sim
