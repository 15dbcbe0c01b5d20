#include "core/follow/target_selector.hpp"

#include <cmath>
#include <algorithm>
#include <iterator>
#include <limits>
#include <sstream>

namespace mwf::follow {

std::optional<double> TargetSelector::SelectionCost(const Pose2& robot, const PersonTrack& p) const {
  const Eigen::Vector2d rel = robot.Inverse().Transform(p.position);
  const double range = rel.norm();
  if (c_.mode == SelectionMode::kGivenPosition) {
    const double d = (p.position - c_.given_position).norm();
    if (d > c_.given_radius_m) return std::nullopt;
    return d;
  }
  if (range > c_.max_select_range_m) return std::nullopt;
  if (c_.mode == SelectionMode::kClosestInFront && std::abs(std::atan2(rel.y(), rel.x())) > c_.front_half_angle_rad)
    return std::nullopt;
  return range;
}

std::optional<PersonTrack> TargetSelector::SelectInitial(const Pose2& robot,
                                                         const std::vector<PersonTrack>& people) const {
  std::optional<PersonTrack> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const PersonTrack& p : people) {
    const std::optional<double> d = SelectionCost(robot, p);
    if (d && *d < best_d) {
      best_d = *d;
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

Eigen::Vector2d TargetSelector::Heading(const Eigen::Vector2d& travel, const Eigen::Vector2d& velocity) const {
  if (travel.norm() >= c_.heading_min_travel_m) return travel.normalized();
  if (velocity.norm() > c_.heading_check_speed_mps) return velocity.normalized();
  return Eigen::Vector2d::Zero();
}

std::optional<ExpectedPersonRegion> TargetSelector::ReacquireRegion(double now_s) const {
  if (state_ != TargetState::kLost) return std::nullopt;
  const double lost_s = std::max(0.0, now_s - last_seen_s_);
  const double gate = c_.reacquire_gate_m + c_.reacquire_gate_growth_mps * std::min(lost_s, c_.reacquire_timeout_s);
  const Eigen::Vector2d to = last_pos_ + heading_ * c_.reach_speed_mps * std::min(lost_s, c_.prediction_horizon_s);
  return ExpectedPersonRegion{last_pos_, to, gate, c_.reach_half_angle_rad};
}

std::optional<ExpectedPersonRegion> TargetSelector::StartRegion(double now_s, const Pose2& robot) const {
  if (state_ != TargetState::kNone || !c_.start_standing || !first_update_s_ ||
      now_s - *first_update_s_ < c_.start_standing_after_s)
    return std::nullopt;
  if (c_.mode == SelectionMode::kGivenPosition)
    return ExpectedPersonRegion{c_.given_position, c_.given_position, c_.given_radius_m, 0.0};
  const Eigen::Vector2d at = robot.Translation();
  if (c_.mode == SelectionMode::kClosest) return ExpectedPersonRegion{at, at, c_.max_select_range_m, 0.0};
  // The wedge ±front_half_angle_rad out to max_select_range_m (ExpectedPersonRegion::Contains: the
  // angle test from `from`, to the length of the segment); no extra radius round the axis.
  const Eigen::Vector2d ahead(std::cos(robot.theta), std::sin(robot.theta));
  return ExpectedPersonRegion{at, at + c_.max_select_range_m * ahead, 0.0, c_.front_half_angle_rad};
}

std::optional<ExpectedPersonRegion> TargetSelector::ExpectedRegion(double now_s, const Pose2& robot) const {
  return state_ == TargetState::kLost ? ReacquireRegion(now_s) : StartRegion(now_s, robot);
}

std::optional<PersonTrack> TargetSelector::Update(double now_s, const Pose2& robot_in_odom,
                                                  const std::vector<PersonTrack>& people) {
  event_.clear();
  if (!first_update_s_) first_update_s_ = now_s;
  std::ostringstream ev;
  // First-seen times of the current tracks (ids never come back, so gone ones are forgotten).
  for (auto it = first_seen_.begin(); it != first_seen_.end();)
    it = std::any_of(people.begin(), people.end(), [&](const PersonTrack& p) { return p.id == it->first; })
             ? std::next(it)
             : first_seen_.erase(it);
  for (const PersonTrack& p : people) first_seen_.try_emplace(p.id, FirstSeen{now_s, p.position});
  auto take = [&](const PersonTrack& p) {
    if (id_ != p.id) history_.clear();
    id_ = p.id;
    last_pos_ = p.position;
    last_vel_ = p.velocity;
    history_.emplace_back(now_s, p.position);
    while (history_.size() > 1 && now_s - history_.front().first > c_.heading_window_s) history_.pop_front();
    last_seen_s_ = now_s;
    state_ = TargetState::kTracking;
    return std::optional<PersonTrack>(p);
  };
  if (state_ == TargetState::kNone) {
    const auto p = SelectInitial(robot_in_odom, people);
    if (!p) return std::nullopt;
    ev << "selected person " << p->id << " as target";
    event_ = ev.str();
    selected_s_ = now_s;
    return take(*p);
  }
  // Settling: people who set off together are confirmed a few scans apart, so for select_settle_s
  // after the choice a person confirmed since then who is better by the selection rule takes the
  // target's place; anyone tracked at the choice never does, nor anyone once the target is gone.
  const auto target =
      std::find_if(people.begin(), people.end(), [&](const PersonTrack& p) { return id_ && p.id == *id_; });
  if (state_ == TargetState::kTracking && now_s - selected_s_ < c_.select_settle_s && target != people.end()) {
    std::vector<PersonTrack> newer;
    std::copy_if(people.begin(), people.end(), std::back_inserter(newer),
                 [&](const PersonTrack& p) { return first_seen_.at(p.id).stamp_s > selected_s_; });
    const std::optional<PersonTrack> best = SelectInitial(robot_in_odom, newer);
    const std::optional<double> target_cost = SelectionCost(robot_in_odom, *target);
    if (best && (!target_cost || *SelectionCost(robot_in_odom, *best) < *target_cost)) {
      ev << "selected person " << best->id << " as target instead of " << *id_ << " (confirmed "
         << now_s - selected_s_ << " s after the choice, closer)";
      event_ = ev.str();
      return take(*best);
    }
  }
  // Same id still tracked: keep it, whatever else is near.
  if (target != people.end()) {
    if (state_ == TargetState::kLost) {
      ++reacquisitions_;
      ev << "target " << target->id << " seen again after " << now_s - last_seen_s_ << " s";
      event_ = ev.str();
    }
    return take(*target);
  }
  if (state_ == TargetState::kTracking) {
    state_ = TargetState::kLost;
    // From the most recent earlier position at least heading_min_travel_m away (a turning target's
    // newest direction; a track stuck on one footfall skips back to before it got stuck).
    Eigen::Vector2d travel = Eigen::Vector2d::Zero();
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if ((history_.back().second - it->second).norm() >= c_.heading_min_travel_m) {
        travel = history_.back().second - it->second;
        break;
      }
    heading_ = Heading(travel, last_vel_);
    ev << "target " << (id_ ? *id_ : 0) << " lost at (" << last_pos_.x() << ", " << last_pos_.y() << ")";
    event_ = ev.str();
  }
  // Lost: only a person close to the target's predicted path may take its place.
  const ExpectedPersonRegion region = *ReacquireRegion(now_s);
  const PersonTrack* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const PersonTrack& p : people) {
    // A track first seen after the loss (or just before it: the target's own new track), never one
    // established long before it.
    const double first_s = first_seen_.at(p.id).stamp_s;
    if (first_s < last_seen_s_ - c_.track_split_grace_s || now_s - first_s < c_.min_candidate_age_s) continue;
    const Eigen::Vector2d h = Heading(p.position - first_seen_.at(p.id).position, p.velocity);
    if (h.squaredNorm() == 0.0 && now_s - first_s < c_.unknown_heading_age_s) continue;
    if (heading_.squaredNorm() > 0.0 && (h.dot(heading_) < 0.0 || p.velocity.dot(heading_) < -c_.against_speed_mps))
      continue;  // walks against the target
    if (!region.Contains(p.position)) continue;
    const double d = (p.position - region.to).norm();  // the most advanced along the path wins
    if (d < best_d) {
      best_d = d;
      best = &p;
    }
  }
  if (best == nullptr) return std::nullopt;
  ++reacquisitions_;
  ev << "re-acquired target as person " << best->id << " (was " << (id_ ? *id_ : 0) << "), " << best_d
     << " m from the end of the predicted path";
  event_ = ev.str();
  return take(*best);
}

}  // namespace mwf::follow
