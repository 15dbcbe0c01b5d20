// The simulator: a fixed-step Box2D world holding the static structure, the robot and the people's
// legs; wheel odometry and the laser sampled at their rates; outputs to observers in time order.
// Deterministic: the same world, people, start, configuration and seed give bit-identical outputs.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "agents/crowd.hpp"
#include "sim/engine/ground_truth.hpp"
#include "sim/engine/sim_config.hpp"
#include "sim/physics/physics_world.hpp"
#include "sim/robot/robot.hpp"
#include "sim/sensors/laser_model.hpp"
#include "sim/sensors/wheel_odometry.hpp"

namespace mwf::scenario {
struct Scenario;
}

namespace mwf::sim {

class Simulation {
 public:
  // World, people and robot start of `scenario`, configured by `config`, random streams from `seed`
  // (one per component: "crowd", "laser", "odometry").
  Simulation(const scenario::Scenario& scenario, const SimConfig& config, std::uint64_t seed);
  // The same from parts (tests, benchmarks).
  Simulation(const world::Geometry& geometry, const std::vector<agents::PersonSpec>& people,
             const Pose2& robot_start, const SimConfig& config, std::uint64_t seed);

  // Observers are called in the order added; they must outlive the simulation's stepping.
  void AddObserver(SimObserver* observer) { observers_.push_back(observer); }
  // A Twist command to the base now (observers may call it from their callbacks).
  void Command(const Twist& cmd);

  // One physics tick: first emits the sensors due at the current time (odometry, then the scan),
  // then advances people, robot and physics by one step.
  void Step();
  // Steps until time_s() >= t_s (the tick at t_s itself is not run).
  void RunUntil(double t_s);

  double time_s() const { return static_cast<double>(tick_) * step_s_; }
  std::int64_t tick() const { return tick_; }
  // Ground truth now.
  GroundTruth Truth() const;
  const Robot& robot() const { return *robot_; }
  const PhysicsWorld& world() const { return *world_; }
  const std::vector<agents::PersonState>& people() const { return crowd_.States(); }
  const SimConfig& config() const { return config_; }
  const WheelOdometry& odometry() const { return *odometry_; }

 private:
  SimConfig config_;
  double step_s_;
  int scan_ticks_, odom_ticks_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Robot> robot_;
  agents::Crowd crowd_;
  std::unique_ptr<LaserModel> laser_;
  std::unique_ptr<WheelOdometry> odometry_;
  std::vector<SimObserver*> observers_;
  std::int64_t tick_ = 0;
  ScanFrame frame_;  // reused buffer
};

}  // namespace mwf::sim
