#include "core/follow/target_selector.hpp"

#include <cmath>
#include <algorithm>
#include <limits>
#include <sstream>

namespace mwf::follow {

std::optional<PersonTrack> TargetSelector::SelectInitial(const Pose2& robot,
                                                         const std::vector<PersonTrack>& people) const {
  std::optional<PersonTrack> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const PersonTrack& p : people) {
    const Eigen::Vector2d rel = robot.Inverse().Transform(p.position);
    const double range = rel.norm();
    double d = range;
    if (c_.mode == SelectionMode::kGivenPosition) {
      d = (p.position - c_.given_position).norm();
      if (d > c_.given_radius_m) continue;
    } else {
      if (range > c_.max_select_range_m) continue;
      if (c_.mode == SelectionMode::kClosestInFront && std::abs(std::atan2(rel.y(), rel.x())) > c_.front_half_angle_rad)
        continue;
    }
    if (d < best_d) {
      best_d = d;
      best = p;
    }
  }
  return best;
}

Eigen::Vector2d TargetSelector::PredictedPosition(double now_s) const {
  if (state_ != TargetState::kLost) return last_pos_;
  Eigen::Vector2d v = last_vel_;
  if (v.norm() > c_.prediction_speed_cap_mps) v *= c_.prediction_speed_cap_mps / v.norm();
  const double dt = std::min(std::max(0.0, now_s - last_seen_s_), c_.prediction_horizon_s);
  return last_pos_ + v * dt;
}

std::optional<PersonTrack> TargetSelector::Update(double now_s, const Pose2& robot_in_odom,
                                                  const std::vector<PersonTrack>& people) {
  event_.clear();
  std::ostringstream ev;
  auto take = [&](const PersonTrack& p) {
    id_ = p.id;
    last_pos_ = p.position;
    last_vel_ = p.velocity;
    last_seen_s_ = now_s;
    state_ = TargetState::kTracking;
    return std::optional<PersonTrack>(p);
  };
  if (state_ == TargetState::kNone) {
    const auto p = SelectInitial(robot_in_odom, people);
    if (!p) return std::nullopt;
    ev << "selected person " << p->id << " as target";
    event_ = ev.str();
    return take(*p);
  }
  // Same id still tracked: keep it, whatever else is near.
  for (const PersonTrack& p : people)
    if (id_ && p.id == *id_) {
      if (state_ == TargetState::kLost) {
        ++reacquisitions_;
        ev << "target " << p.id << " seen again after " << now_s - last_seen_s_ << " s";
        event_ = ev.str();
      }
      return take(p);
    }
  if (state_ == TargetState::kTracking) {
    state_ = TargetState::kLost;
    max_id_at_loss_ = id_ ? *id_ : 0;
    for (const PersonTrack& p : people) max_id_at_loss_ = std::max(max_id_at_loss_, p.id);
    ev << "target " << (id_ ? *id_ : 0) << " lost at (" << last_pos_.x() << ", " << last_pos_.y() << ")";
    event_ = ev.str();
  }
  // Lost: only a person close to where the target should be may take its place. Within the time
  // limit the gate is centred on the prediction; after it, on the last-seen position.
  const double lost_s = now_s - last_seen_s_;
  const bool in_time = lost_s <= c_.reacquire_timeout_s;
  const Eigen::Vector2d centre = in_time ? PredictedPosition(now_s) : last_pos_;
  const PersonTrack* best = nullptr;
  double best_d = c_.reacquire_gate_m + c_.reacquire_gate_growth_mps * std::min(lost_s, c_.reacquire_timeout_s);
  for (const PersonTrack& p : people) {
    // A new track that appeared near the prediction, never one established before the loss.
    if (p.id <= max_id_at_loss_) continue;
    const double vc = p.velocity.norm(), vt = last_vel_.norm();
    if (vc > c_.heading_check_speed_mps && vt > c_.heading_check_speed_mps && p.velocity.dot(last_vel_) <= 0.0) continue;
    const double d = (p.position - centre).norm();
    if (d <= best_d) {
      best_d = d;
      best = &p;
    }
  }
  if (best == nullptr) return std::nullopt;
  ++reacquisitions_;
  ev << "re-acquired target as person " << best->id << " (was " << (id_ ? *id_ : 0) << "), " << best_d
     << " m from the prediction";
  event_ = ev.str();
  return take(*best);
}

}  // namespace mwf::follow
