// The person follower (paper II-C): keep a fixed distance to the target with one PID on the distance
// error for linear velocity and a separate PID on the bearing for angular velocity, within the base's
// velocity and acceleration limits, with safety stops. Only vx and wz are commanded, also on the
// holonomic Dingo-O, as in the paper.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/follow/pid.hpp"
#include "core/follow/safety.hpp"
#include "core/follow/target_selector.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "core/types/people.hpp"

namespace mwf::follow {

struct FollowerConfig {
  double follow_distance_m = 1.0;
  double min_clearance_to_target_m = 0.6;  // never drive forward when the target is closer
  PidGains linear{0.9, 0.1, 0.15, 0.0, 1.3, 0.1};
  PidGains angular{1.8, 0.0, 0.15, -4.0, 4.0, 0.5};
  double max_linear_mps = 1.3;
  double max_linear_accel_mps2 = 1.0;
  double max_angular_rps = 4.0;
  double max_angular_accel_rps2 = 2.0;
  double turn_slowdown_rad = 1.2;    // linear speed scales with cos-like factor of the bearing up to this
  double stale_timeout_s = 0.25;     // scans or odometry older than this → stop
  double search_speed_mps = 0.4;     // speed toward the last-seen position while the target is lost
  double velocity_feedforward = 1.0; // fraction of the target's speed along the heading added to vx
  double feedforward_fade_m = 0.25;  // ...fading out linearly as the robot gets this much closer than
                                     // follow_distance (a stopping target's velocity estimate lags)
  TargetSelectorConfig target;
  SafetyConfig safety;
  bool operator==(const FollowerConfig&) const = default;
};

enum class FollowState { kWaitingForTarget, kFollowing, kSearching, kLostWaiting, kStale };
const char* ToString(FollowState s);

// Everything the follower needs for one control step. People and robot pose in the odometry frame;
// the scan is the raw (unfiltered) one, in the laser frame.
struct FollowerInput {
  double now_s = 0.0;
  std::optional<double> last_scan_stamp_s;
  std::optional<double> last_odom_stamp_s;
  Pose2 robot_in_odom;
  std::vector<PersonTrack> people;
  const LaserScan* raw_scan = nullptr;
  Pose2 laser_in_base;
};

struct FollowerOutput {
  Twist command;
  FollowState state = FollowState::kWaitingForTarget;
  std::optional<std::uint32_t> target_id;
  double target_distance_m = NAN;  // measured this step, NaN when not seen
  double target_bearing_rad = NAN;
  bool safety_limited = false;
  std::string event;  // a state change worth logging, "" otherwise
};

class Follower {
 public:
  explicit Follower(FollowerConfig c = {});
  // One control step; call at the control rate (e.g. per scan).
  FollowerOutput Update(const FollowerInput& in);
  const TargetSelector& selector() const { return selector_; }

 private:
  Twist RateLimit(const Twist& desired, double dt_s) const;

  FollowerConfig c_;
  TargetSelector selector_;
  Pid linear_pid_;
  Pid angular_pid_;
  Twist last_cmd_;
  std::optional<double> last_update_s_;
  FollowState last_state_ = FollowState::kWaitingForTarget;
};

}  // namespace mwf::follow
