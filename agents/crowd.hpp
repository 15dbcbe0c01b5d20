// The simulated people of a scenario: scripted walkers, the leader (walks its route, waits while
// the robot lags behind) and bystanders (walk in front of / across the robot's path, optionally
// starting on a trigger). Pure kinematics: the simulator turns each leg state into a kinematic
// body. Deterministic: per-person variation (cadence, first leg) comes from mwf::Rng.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "agents/gait.hpp"
#include "agents/person_state.hpp"
#include "agents/route.hpp"
#include "agents/route_follower.hpp"
#include "core/types/pose2.hpp"
#include "core/types/rng.hpp"

namespace mwf::agents {

// When a person starts walking its route. With neither condition set it starts at t = 0; with
// both, it starts when either is met.
struct Trigger {
  double time_s = 0.0;                              // start at this sim time (<= 0: at once unless a robot condition is set)
  bool use_robot_point = false;                     // start when the robot comes near `robot_point`
  Eigen::Vector2d robot_point = Eigen::Vector2d::Zero();
  double robot_within_m = 0.0;
};

struct PersonSpec {
  std::string name;
  Role role = Role::kWalker;
  Pose2 start;                               // body centre and heading
  std::vector<Waypoint> route;
  double speed_mps = 1.0;                    // default walking speed
  double accel_mps2 = 0.5;
  double turn_radius_m = 0.5;
  double leg_radius_m = 0.06;               // bare leg at laser (shin) height
  double hip_width_m = 0.2;
  // Per person (Crowd draws it from the person's stream): trousers widen the leg to a radius
  // uniform in [leg_radius_m − 0.01, leg_radius_m + trouser_extra_max_m] (0.05–0.09 m by default:
  // cross-sections 0.10–0.18 m wide), or, with skirt_probability, a skirt or long coat hides both
  // legs in one hem of half-width uniform in [0.10, 0.14] m around the leg centres
  // (PersonState::skirt_radius_m; standing, one cluster 0.40–0.48 m wide). Widths as in the real
  // labelled leg clusters of leg_tracker (../shared/data; median width 0.12–0.18 m by range, Leigh
  // et al. 2015) and the calf breadths of adult anthropometry (0.10–0.13 m, Gordon et al. 1989,
  // ANSUR) plus cloth. Both are off by default (identical bare legs, as the scenario tests and the
  // paper matrix were pinned with): with trousers the filtered corridor run of
  // ClosedLoop.PeopleFilterKeepsTheCorridorMapWithClearpathSettings mapped worse than the raw one, and
  // the tracker (core/tracking) pairs two legs into a person, so it never follows a skirted leader.
  // `mwf train-legs` turns both on for its training scans (sim_data.hpp).
  double trouser_extra_max_m = 0.0;
  double skirt_probability = 0.0;
  double cadence_jitter = 0.03;              // std dev of the per-person cadence factor
  Trigger trigger;
  // Leader: wait while the robot is farther than wait_distance_m, resume once it is closer than
  // resume_distance_m (body centre to robot centre).
  double wait_distance_m = 2.5;
  double resume_distance_m = 1.8;
  // Everyone: stop (braking at accel_mps2) and stand while the robot's centre is less than
  // yield_distance_m + braking distance ahead and within yield_half_width_m to the side of the
  // walking direction (so kinematic legs do not walk into the robot); 0 = off.
  double yield_distance_m = 0.9;
  double yield_half_width_m = 0.55;
  // Leaves the world once its route is done (out through a door, off the map): from then on it is
  // neither seen by the laser nor touched by the robot (PersonState::gone).
  bool leaves_at_end = false;
};

class Crowd {
 public:
  Crowd() = default;
  // People at their start poses, standing. `rng` is the crowd's stream; each person draws from
  // rng.Child(name).
  Crowd(const std::vector<PersonSpec>& specs, const Rng& rng);

  // Advances every person from t_s to t_s + dt_s; robot_pose is the robot's true pose at t_s.
  // Afterwards States() hold the people at t_s + dt_s; each velocity is the displacement over dt_s.
  void Step(double t_s, double dt_s, const Pose2& robot_pose);

  const std::vector<PersonState>& States() const { return states_; }
  const std::vector<PersonSpec>& Specs() const { return specs_; }

 private:
  struct Agent {
    RouteFollower body;
    Gait gait;
    bool started = false;
    bool waiting = false;  // leader waiting for the robot
  };
  void Fill(std::size_t i, const Eigen::Vector2d& prev_position, const std::array<LegState, 2>& prev_legs,
            double dt_s);
  std::vector<PersonSpec> specs_;
  std::vector<Agent> agents_;
  std::vector<PersonState> states_;
};

}  // namespace mwf::agents
