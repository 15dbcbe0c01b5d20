// What the simulator emits: scans with per-beam labels and the ground truth at their stamp, and
// wheel odometry; the observer interface every consumer (pipeline, bag writer, tests) implements.
#pragma once

#include <vector>

#include "agents/person_state.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "core/types/pose2.hpp"
#include "sim/physics/labels.hpp"
#include "sim/physics/physics_world.hpp"

namespace mwf::sim {

// The true state of the world at one instant (world frame).
struct GroundTruth {
  double stamp_s = 0.0;
  Pose2 robot_pose;                         // base frame in the world
  Twist robot_velocity;                     // true body-frame velocity
  Pose2 laser_pose;                         // laser frame in the world
  std::vector<agents::PersonState> people;  // position, velocity, legs of every person
  ContactCounts contacts;                   // robot contacts so far
};

// One laser scan as the robot sees it, the label of each beam and the truth at the scan's stamp.
struct ScanFrame {
  LaserScan scan;
  std::vector<BeamLabel> labels;  // one per beam
  GroundTruth truth;
};

// Receives the simulator's outputs in time order (at equal stamps: odometry, then the scan).
// Commands given to the simulation are reported too, so recorders can log /cmd_vel.
class SimObserver {
 public:
  virtual ~SimObserver() = default;
  virtual void OnOdometry(const Odometry& /*odom*/) {}
  virtual void OnScan(const ScanFrame& /*frame*/) {}
  virtual void OnCommand(double /*stamp_s*/, const Twist& /*cmd*/) {}
};

}  // namespace mwf::sim
