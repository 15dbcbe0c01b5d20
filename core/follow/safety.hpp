// Safety limits on the follower's command from the raw (unfiltered) scan: slow down and stop for
// obstacles and people in the direction of travel; never move where the scanner cannot see.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "core/types/pose2.hpp"

namespace mwf::follow {

struct SafetyConfig {
  double footprint_front_m = 0.276;   // base frame: front edge of the body (Dingo-D 0.552/2)
  double footprint_half_width_m = 0.26;
  double lateral_margin_m = 0.10;     // extra width of the swept corridor on each side
  double stop_distance_m = 0.25;      // free distance ahead at which forward speed is zero
  double slow_distance_m = 1.2;       // free distance beyond which speed is not limited
  double max_decel_mps2 = 1.0;        // v ≤ sqrt(2·a·(d − stop)): can always brake in time
  double target_exclusion_radius_m = 0.45;  // points this close to the followed person are the
                                            // target's (its clearance is handled separately)
  bool operator==(const SafetyConfig&) const = default;
};

struct SafetyResult {
  Twist command;
  double free_distance_m = 0.0;  // free space ahead of the footprint along the corridor
  bool limited = false;          // the command was reduced
};

// Free distance (m) ahead of the footprint's front edge along a straight corridor of the footprint's
// width (plus margins) pointing at `heading_rad` in the base frame (0 = straight ahead); infinity
// when nothing is in it. Points near `target_in_base` are ignored.
double FreeDistance(const LaserScan& raw_scan, const Pose2& laser_in_base, double heading_rad,
                    const std::optional<Eigen::Vector2d>& target_in_base, const SafetyConfig& c);

// The heading (base frame) closest to `desired_rad`, within ±max_deviation_rad in steps of step_rad,
// whose corridor is free for at least `needed_m`; `desired_rad` itself when it is free or when no
// candidate is (then the caller's safety limit stops the robot). Lets the follower steer around a
// corner that clips its body instead of pressing into it.
double SteerAroundObstacles(const LaserScan& raw_scan, const Pose2& laser_in_base, double desired_rad,
                            double needed_m, const std::optional<Eigen::Vector2d>& target_in_base,
                            const SafetyConfig& c, double max_deviation_rad = 1.2, double step_rad = 0.1);

// Limits `command` (body frame) using the raw scan taken with the laser at `laser_in_base`.
// Backward motion is never allowed (a 270° scanner does not see behind the robot) and lateral
// motion is removed. `target_in_base`, when given, excludes the followed person's own points.
SafetyResult LimitForSafety(const Twist& command, const LaserScan& raw_scan, const Pose2& laser_in_base,
                            const std::optional<Eigen::Vector2d>& target_in_base, const SafetyConfig& c);

}  // namespace mwf::follow
