// Choosing and keeping the person to follow (paper II-C: "a detected person closest to the robot is
// selected"). The target is kept by track id through occlusions and crossings; when its track is
// lost only a person near the target's predicted position, within a gate and a time limit, may
// take its place; it must be a track that started after the loss (a person tracked all along, e.g.
// a bystander, is never taken for the lost target), and one walking against the target's last
// direction is not either. All positions are in the tracking (odometry) frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/types/people.hpp"
#include "core/types/pose2.hpp"

namespace mwf::follow {

enum class SelectionMode { kClosest, kClosestInFront, kGivenPosition };

struct TargetSelectorConfig {
  SelectionMode mode = SelectionMode::kClosestInFront;
  double max_select_range_m = 4.0;       // candidates farther than this are never selected at the start
  double front_half_angle_rad = 1.0472;  // 60°: "in front" for kClosestInFront
  Eigen::Vector2d given_position = Eigen::Vector2d::Zero();  // kGivenPosition, odometry frame
  double given_radius_m = 1.0;           // kGivenPosition: accept the closest person within this
  double reacquire_gate_m = 0.8;         // a candidate must be this close to the predicted position...
  double reacquire_gate_growth_mps = 0.3;  // ...a gate that widens this much per second lost
  double reacquire_timeout_s = 4.0;      // after this, the gate stops growing and centres on last-seen
  double prediction_speed_cap_mps = 1.5; // the predicted position uses at most this speed
  double prediction_horizon_s = 3.0;     // and extrapolates at most this long
  double heading_check_speed_mps = 0.2;  // when both the lost target and a candidate move faster than
                                         // this, the candidate must move the same way (cos > 0)
};

enum class TargetState { kNone, kTracking, kLost };

// Keeps the identity of the followed person across tracker updates.
class TargetSelector {
 public:
  explicit TargetSelector(TargetSelectorConfig c = {}) : c_(c) {}

  // Updates with this step's people (odometry frame) and robot pose; returns the target's track
  // when it is visible this step.
  std::optional<PersonTrack> Update(double now_s, const Pose2& robot_in_odom, const std::vector<PersonTrack>& people);

  TargetState state() const { return state_; }
  std::optional<std::uint32_t> target_id() const { return id_; }
  // Where the target is expected now (odometry frame); valid in kTracking and kLost.
  Eigen::Vector2d PredictedPosition(double now_s) const;
  Eigen::Vector2d LastSeenPosition() const { return last_pos_; }
  double LostForS(double now_s) const { return state_ == TargetState::kLost ? now_s - last_seen_s_ : 0.0; }
  int reacquisitions() const { return reacquisitions_; }
  // Human-readable description of the last state change ("" when none this step).
  const std::string& event() const { return event_; }

 private:
  std::optional<PersonTrack> SelectInitial(const Pose2& robot, const std::vector<PersonTrack>& people) const;

  TargetSelectorConfig c_;
  TargetState state_ = TargetState::kNone;
  std::optional<std::uint32_t> id_;
  Eigen::Vector2d last_pos_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_vel_ = Eigen::Vector2d::Zero();
  double last_seen_s_ = 0.0;
  int reacquisitions_ = 0;
  std::string event_;
  std::uint32_t max_id_at_loss_ = 0;  // only tracks started after the loss may take the target's place
};

}  // namespace mwf::follow
