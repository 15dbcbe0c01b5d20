#include "core/follow/follower.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::follow {

const char* ToString(FollowState s) {
  switch (s) {
    case FollowState::kWaitingForTarget: return "waiting_for_target";
    case FollowState::kFollowing: return "following";
    case FollowState::kSearching: return "searching";
    case FollowState::kLostWaiting: return "lost_waiting";
    case FollowState::kStale: return "stale_input";
  }
  return "?";
}

Follower::Follower(FollowerConfig c)
    : c_(c), selector_(c.target), linear_pid_(c.linear), angular_pid_(c.angular) {}

Twist Follower::RateLimit(const Twist& d, double dt) const {
  Twist out;
  const double dv = c_.max_linear_accel_mps2 * dt, dw = c_.max_angular_accel_rps2 * dt;
  out.vx = std::clamp(d.vx, last_cmd_.vx - dv, last_cmd_.vx + dv);
  out.wz = std::clamp(d.wz, last_cmd_.wz - dw, last_cmd_.wz + dw);
  out.vx = std::clamp(out.vx, 0.0, c_.max_linear_mps);
  out.wz = std::clamp(out.wz, -c_.max_angular_rps, c_.max_angular_rps);
  return out;
}

FollowerOutput Follower::Update(const FollowerInput& in) {
  FollowerOutput out;
  const double dt = last_update_s_ ? std::max(0.0, in.now_s - *last_update_s_) : 0.0;
  last_update_s_ = in.now_s;

  // Stale or missing inputs: stop now (the base's own command timeout is the second line of defence).
  const bool stale = !in.last_scan_stamp_s || !in.last_odom_stamp_s || in.raw_scan == nullptr ||
                     in.now_s - *in.last_scan_stamp_s > c_.stale_timeout_s ||
                     in.now_s - *in.last_odom_stamp_s > c_.stale_timeout_s;
  if (stale) {
    out.state = FollowState::kStale;
    if (last_state_ != FollowState::kStale) out.event = "inputs stale: stopping";
    last_state_ = out.state;
    linear_pid_.Reset();
    angular_pid_.Reset();
    last_cmd_ = {};
    out.command = {};
    out.target_id = selector_.target_id();
    return out;
  }

  const auto target = selector_.Update(in.now_s, in.robot_in_odom, in.people);
  out.event = selector_.event();
  out.target_id = selector_.target_id();
  const Pose2 odom_to_base = in.robot_in_odom.Inverse();

  Twist desired;
  std::optional<Eigen::Vector2d> target_in_base;
  double steer_heading = NAN;
  if (target) {
    out.state = FollowState::kFollowing;
    const Eigen::Vector2d rel = odom_to_base.Transform(target->position);
    target_in_base = rel;
    out.target_distance_m = rel.norm();
    out.target_bearing_rad = std::atan2(rel.y(), rel.x());
    const double dist_err = out.target_distance_m - c_.follow_distance_m;
    // Feed-forward of the target's own speed along our heading: the PID then only corrects the
    // distance error instead of having to integrate up the cruise speed.
    const double ff = c_.velocity_feedforward * odom_to_base.Transform(target->position + target->velocity).x() -
                      c_.velocity_feedforward * rel.x();
    const double ff_scale = std::clamp(1.0 + dist_err / c_.feedforward_fade_m, 0.0, 1.0);
    desired.vx = std::max(0.0, linear_pid_.Update(dist_err, -out.target_distance_m, dt) + ff_scale * std::max(0.0, ff));
    // Steer for the free heading nearest the target's bearing (a corner that clips the body is
    // passed instead of pressed into); the heading error drives the angular PID.
    const double needed = std::min(c_.safety.slow_distance_m, std::max(0.0, out.target_distance_m - c_.follow_distance_m));
    const double heading = needed > c_.safety.stop_distance_m
                               ? SteerAroundObstacles(*in.raw_scan, in.laser_in_base, out.target_bearing_rad, needed,
                                                      target_in_base, c_.safety)
                               : out.target_bearing_rad;
    desired.wz = angular_pid_.Update(heading, -heading, dt);
    steer_heading = heading;
    if (out.target_distance_m < c_.min_clearance_to_target_m) desired.vx = 0.0;
  } else if (selector_.state() == TargetState::kLost) {
    // Drive toward where the target should be (reveals it after a corner), then wait there.
    const Eigen::Vector2d rel = odom_to_base.Transform(selector_.PredictedPosition(in.now_s));
    const double bearing = std::atan2(rel.y(), rel.x());
    const bool in_time = selector_.LostForS(in.now_s) <= c_.target.reacquire_timeout_s;
    if (in_time && rel.norm() > c_.follow_distance_m * 0.5) {
      out.state = FollowState::kSearching;
      desired.vx = std::min(c_.search_speed_mps, 0.5 * rel.norm());
      const double heading = SteerAroundObstacles(*in.raw_scan, in.laser_in_base, bearing,
                                                  std::min(c_.safety.slow_distance_m, rel.norm()), std::nullopt,
                                                  c_.safety);
      desired.wz = angular_pid_.Update(heading, -heading, dt);
      steer_heading = heading;
    } else {
      out.state = FollowState::kLostWaiting;
      linear_pid_.Reset();
      angular_pid_.Reset();
    }
  } else {
    out.state = FollowState::kWaitingForTarget;
  }
  if (out.state == FollowState::kLostWaiting && last_state_ != FollowState::kLostWaiting && out.event.empty())
    out.event = "target not re-acquired: stopped, waiting";

  // Turn first when the steering heading is far off the robot's.
  if (std::isfinite(steer_heading)) {
    const double f = std::clamp(1.0 - std::abs(steer_heading) / c_.turn_slowdown_rad, 0.0, 1.0);
    desired.vx *= f;
  }
  const SafetyResult safe = LimitForSafety(desired, *in.raw_scan, in.laser_in_base, target_in_base, c_.safety);
  out.safety_limited = safe.limited;
  out.command = RateLimit(safe.command, dt);
  // Safety reductions apply at once (braking is limited by the base, not by our rate limiter).
  out.command.vx = std::min(out.command.vx, safe.command.vx);
  last_cmd_ = out.command;
  last_state_ = out.state;
  return out;
}

}  // namespace mwf::follow
