// Choosing and keeping the person to follow (paper II-C: "a detected person closest to the robot is
// selected"). The target is kept by track id through occlusions and crossings; when its track is
// lost only a person near the target's predicted path, within a gate and a time limit, may take its
// place. The path runs from the last-seen position along the heading at the loss, so a target that
// stopped out of sight (waiting around a corner) is inside it too. The new person must be a track
// that started after the loss or just before it (a person tracked all along, e.g. a bystander, is
// never taken for the lost target), old enough for its heading to be known, and not walking against
// the target's heading. All positions are in the tracking (odometry) frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <utility>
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
  bool start_standing = true;            // before a target is chosen, the tracker may start a person
                                         // standing in the selection zone without walking δ (StartRegion):
                                         // a user stands in front of the robot to be followed...
  double start_standing_after_s = 2.0;   // ...from this long after the selector's first update on, so
                                         // that people who set off walking are chosen by δ as before
  double select_settle_s = 1.0;          // for this long after the first choice, a person confirmed
                                         // since then who is closer (by the mode's measure) is chosen
                                         // instead: people who set off together are confirmed a few
                                         // scans apart (0 = keep the first choice)
  double reacquire_gate_m = 0.8;         // a candidate must be this close to the predicted position...
  double reacquire_gate_growth_mps = 0.3;  // ...a gate that widens this much per second lost
  double reacquire_timeout_s = 4.0;      // after this the gate stops growing (and the follower stops
                                         // searching)
  double prediction_speed_cap_mps = 1.5; // the predicted position uses at most this speed
  double prediction_horizon_s = 3.0;     // and extrapolates at most this long
  double reach_half_angle_rad = 0.7854;  // 45°: the region also holds the wedge this far either side of
                                         // the heading (a turn made out of sight, e.g. round a corner)
  double reach_speed_mps = 1.5;          // the re-acquisition path runs along the last heading as far as
                                         // a brisk walker gets in the time lost (up to the horizon): the
                                         // velocity at the loss is often underestimated (one leg seen,
                                         // the target speeding up round a corner)
  double track_split_grace_s = 1.0;      // a track started this long before the loss may be the
                                         // target's own new track (its old one lingered on a ghost)
  double min_candidate_age_s = 0.3;      // a new track must be this old to be taken (its velocity,
                                         // and so the heading check, means little before)...
  double unknown_heading_age_s = 1.0;    // ...and this old while its heading is unknown (it moved less
                                         // than heading_min_travel_m and is slower than heading_check)
  double heading_check_speed_mps = 0.2;  // a velocity faster than this gives a heading when the path
                                         // is too short; a candidate with a known heading must not
                                         // move against the lost target's (cos < 0)
  double against_speed_mps = 0.1;        // a candidate whose velocity points against the lost target's
                                         // heading by more than this is never taken, even while its
                                         // own heading is unknown (a slow, one-legged track of a
                                         // bystander walking towards the robot)
  double heading_window_s = 3.0;         // the target's heading at a loss points from its most recent
  double heading_min_travel_m = 0.5;     // position in this window at least this far from the last one
                                         // (a track stuck on one footfall, or coasting, for its last
                                         // second reports no velocity); else its velocity's direction
                                         // when faster than heading_check
  bool operator==(const TargetSelectorConfig&) const = default;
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
  // While lost: where the target may be re-acquired: from the last-seen position along the heading
  // at the loss (when known) for reach_speed_mps × the time lost (at most the horizon), radius =
  // the gate, widened to a wedge of ±reach_half_angle_rad. The tracker may start a standing person there.
  std::optional<ExpectedPersonRegion> ReacquireRegion(double now_s) const;
  // Before a target is chosen (kNone, start_standing, start_standing_after_s since the first
  // Update): the zone SelectInitial picks from, as a region (the front wedge up to
  // max_select_range_m for kClosestInFront, the disc of that radius for kClosest, the
  // given_radius_m disc for kGivenPosition); else nullopt.
  std::optional<ExpectedPersonRegion> StartRegion(double now_s, const Pose2& robot_in_odom) const;
  // Where the tracker may start a standing person now: ReacquireRegion while lost, StartRegion
  // before a target is chosen, nothing while tracking.
  std::optional<ExpectedPersonRegion> ExpectedRegion(double now_s, const Pose2& robot_in_odom) const;
  double LostForS(double now_s) const { return state_ == TargetState::kLost ? now_s - last_seen_s_ : 0.0; }
  int reacquisitions() const { return reacquisitions_; }
  // Human-readable description of the last state change ("" when none this step).
  const std::string& event() const { return event_; }

 private:
  std::optional<PersonTrack> SelectInitial(const Pose2& robot, const std::vector<PersonTrack>& people) const;
  // The selection rule's measure of p (range, or distance to the given position; lower is better),
  // or nullopt when p may not be selected (too far, behind, away from the given position).
  std::optional<double> SelectionCost(const Pose2& robot, const PersonTrack& p) const;

  TargetSelectorConfig c_;
  TargetState state_ = TargetState::kNone;
  std::optional<std::uint32_t> id_;
  Eigen::Vector2d last_pos_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_vel_ = Eigen::Vector2d::Zero();
  std::deque<std::pair<double, Eigen::Vector2d>> history_;  // target positions over heading_window_s
  Eigen::Vector2d heading_ = Eigen::Vector2d::Zero();        // unit heading at the loss, zero if unknown
  double last_seen_s_ = 0.0;
  double selected_s_ = 0.0;  // time of the first choice
  std::optional<double> first_update_s_;
  int reacquisitions_ = 0;
  std::string event_;
  struct FirstSeen {
    double stamp_s;
    Eigen::Vector2d position;
  };
  std::map<std::uint32_t, FirstSeen> first_seen_;  // when and where each current track was first seen
  // Unit heading from a displacement when at least heading_min_travel_m, else from a velocity faster
  // than heading_check_speed_mps, else zero (unknown). Used for the target at its loss (its recent
  // path) and for candidates (their path since first seen).
  Eigen::Vector2d Heading(const Eigen::Vector2d& travel, const Eigen::Vector2d& velocity) const;
};

}  // namespace mwf::follow
