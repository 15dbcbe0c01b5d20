// The robot's scripted drive along its scenario route (used until the person follower drives it):
// a reference point moves along the smoothed route with the route's speed profile
// (agents::RouteFollower: acceleration-limited, slowing before turns, pausing at waypoints), never
// more than lookahead_m of arc length ahead of the robot; the robot steers to it by pure pursuit
// (Coulter 1992, "Implementation of the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-92-01)
// and stops while a person stands close ahead. Uses the simulator's ground truth (a sim-only tool).
#pragma once

#include "agents/route_follower.hpp"
#include "sim/engine/ground_truth.hpp"
#include "sim/engine/sim_config.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::sim {

class Simulation;

class ScriptedDriver : public SimObserver {
 public:
  // Drives along `route` from `start`; `robot` gives the footprint for the people stop zone.
  ScriptedDriver(const scenario::RobotRoute& route, const Pose2& start, const RobotConfig& robot,
                 const DriverConfig& config);

  // The command for the truth at one instant; dt_s is the time since the previous call.
  Twist Compute(const GroundTruth& truth, double dt_s);
  // Commands `sim` on every scan (40 Hz by default, well inside the command timeout).
  void Attach(Simulation* sim) { sim_ = sim; }
  void OnScan(const ScanFrame& frame) override;

  // True once the reference has reached the route's end and the robot is there.
  bool Done() const { return done_; }
  double reference_arc_length_m() const { return reference_.ArcLength(); }
  double robot_arc_length_m() const { return robot_s_; }

 private:
  bool PersonAhead(const GroundTruth& truth) const;

  DriverConfig config_;
  RobotConfig robot_;
  agents::RouteFollower reference_;
  double robot_s_ = 0.0;
  double last_stamp_s_ = -1.0;
  bool done_ = false;
  Simulation* sim_ = nullptr;
};

}  // namespace mwf::sim
