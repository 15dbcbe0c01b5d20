#include "sim/engine/scripted_driver.hpp"

#include <algorithm>
#include <cmath>

#include "sim/engine/simulation.hpp"

namespace mwf::sim {

ScriptedDriver::ScriptedDriver(const scenario::RobotRoute& route, const Pose2& start, const RobotConfig& robot,
                               const DriverConfig& config)
    : config_(config), robot_(robot) {
  agents::FollowerLimits limits;
  limits.default_speed_mps = route.cruise_speed_mps;
  limits.accel_mps2 = route.accel_mps2;
  limits.lateral_accel_mps2 = route.lateral_accel_mps2;
  limits.turn_radius_m = route.turn_radius_m;
  reference_ = agents::RouteFollower(start.Translation(), start.theta, route.waypoints, limits);
}

bool ScriptedDriver::PersonAhead(const GroundTruth& truth) const {
  const Pose2 inv = truth.robot_pose.Inverse();
  for (const auto& p : truth.people) {
    if (p.gone) continue;
    const Eigen::Vector2d q = inv.Transform(p.position);
    if (q.x() > 0.0 && q.x() < robot_.length_m / 2 + config_.people_stop_distance_m &&
        std::abs(q.y()) < config_.people_stop_half_width_m)
      return true;
  }
  return false;
}

Twist ScriptedDriver::Compute(const GroundTruth& truth, double dt_s) {
  const agents::Path& path = reference_.path();
  const Eigen::Vector2d robot_xy = truth.robot_pose.Translation();
  // Robot progress: the nearest path point in a window around the last progress.
  double best_s = robot_s_, best_d = (path.PointAt(robot_s_) - robot_xy).squaredNorm();
  for (double s = std::max(0.0, robot_s_ - 0.2); s <= std::min(path.Length(), robot_s_ + 1.0); s += 0.01) {
    const double d = (path.PointAt(s) - robot_xy).squaredNorm();
    if (d < best_d) best_d = d, best_s = s;
  }
  robot_s_ = best_s;
  // Reference: moves with the route's speed profile, held while too far ahead of the robot.
  reference_.Step(dt_s, reference_.ArcLength() - robot_s_ > config_.lookahead_m);

  const Eigen::Vector2d e = truth.robot_pose.Inverse().Transform(reference_.Position());
  const double dist = e.norm();
  const double bearing = std::atan2(e.y(), e.x());
  Twist cmd;
  if (dist <= config_.stop_gap_m + 0.01) {
    done_ = reference_.Finished();
    return cmd;  // at the reference: stand
  }
  done_ = false;
  if (std::abs(bearing) > config_.turn_in_place_rad) {
    cmd.wz = std::clamp(1.5 * bearing, -1.0, 1.0);  // turn towards the reference on the spot
    return cmd;
  }
  cmd.vx = std::min(config_.gain_per_s * (dist - config_.stop_gap_m), robot_.max_speed_mps);
  if (PersonAhead(truth)) cmd.vx = 0.0;
  // Pure pursuit: the arc through the reference point has curvature 2·e_y / |e|².
  cmd.wz = cmd.vx > 0.0 ? cmd.vx * 2.0 * e.y() / (dist * dist) : 0.0;
  return cmd;
}

void ScriptedDriver::OnScan(const ScanFrame& frame) {
  const double dt = last_stamp_s_ < 0.0 ? 0.0 : frame.truth.stamp_s - last_stamp_s_;
  last_stamp_s_ = frame.truth.stamp_s;
  const Twist cmd = Compute(frame.truth, dt);
  if (sim_ != nullptr) sim_->Command(cmd);
}

}  // namespace mwf::sim
