// Kinematic motion of a body along a route: smooth speed profile (acceleration-limited, slowing
// before turns, stopping at pauses and at the end), pauses, and an external hold (the leader's
// wait). Used for pedestrians' bodies; also usable as the reference for the robot's scripted drive.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "agents/route.hpp"
#include "core/types/pose2.hpp"

namespace mwf::agents {

struct FollowerLimits {
  double default_speed_mps = 1.0;   // speed where a waypoint gives none
  double accel_mps2 = 0.5;          // |dv/dt| limit (start, stop, speed changes)
  double lateral_accel_mps2 = 0.6;  // v^2 * curvature limit in turns
  double turn_radius_m = 0.5;       // corner rounding of the path
  double min_speed_mps = 0.05;      // floor while moving (so tight turns still progress)
};

class RouteFollower {
 public:
  RouteFollower() = default;
  // Route from `start` through `waypoints` (the start itself is not a waypoint).
  RouteFollower(const Eigen::Vector2d& start, double start_heading_rad, const std::vector<Waypoint>& waypoints,
                const FollowerLimits& limits);

  // Advances by dt_s. While `hold` is true the body decelerates to a stop and stays there.
  void Step(double dt_s, bool hold);

  Eigen::Vector2d Position() const { return path_.PointAt(s_m_); }
  Eigen::Vector2d Velocity() const;
  double Heading() const;                 // rad; the start heading until the body first moves
  double Speed() const { return v_mps_; }  // m/s along the path
  double ArcLength() const { return s_m_; }
  bool Pausing() const { return pause_left_s_ > 0.0; }
  bool Finished() const;                  // at the end of the route and stopped
  const Path& path() const { return path_; }

 private:
  double TargetSpeed() const;
  Path path_;
  FollowerLimits limits_;
  std::vector<double> stop_s_;      // arc length of each waypoint
  std::vector<double> speed_mps_;   // speed on the way to each waypoint
  std::vector<double> pause_s_;     // pause at each waypoint
  std::size_t next_ = 0;            // index of the next waypoint not yet reached
  double s_m_ = 0.0, v_mps_ = 0.0, pause_left_s_ = 0.0;
  double start_heading_rad_ = 0.0;
  bool moved_ = false;
};

}  // namespace mwf::agents
