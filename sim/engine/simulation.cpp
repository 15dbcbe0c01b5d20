#include "sim/engine/simulation.hpp"

#include <cmath>

#include "sim/scenario/scenario.hpp"

namespace mwf::sim {

Simulation::Simulation(const scenario::Scenario& scenario, const SimConfig& config, std::uint64_t seed)
    : Simulation(scenario.geometry, scenario.people, scenario.robot.start, config, seed) {}

Simulation::Simulation(const world::Geometry& geometry, const std::vector<agents::PersonSpec>& people,
                       const Pose2& robot_start, const SimConfig& config, std::uint64_t seed)
    : config_(config),
      step_s_(config.step_s()),
      scan_ticks_(TicksPerPeriod(config.physics_rate_hz, config.laser.rate_hz, "laser.rate_hz")),
      odom_ticks_(TicksPerPeriod(config.physics_rate_hz, config.odometry.rate_hz, "odometry.rate_hz")),
      world_(std::make_unique<PhysicsWorld>(geometry)),
      robot_(std::make_unique<Robot>(*world_, config.robot, robot_start)),
      crowd_(people, Rng(seed, "crowd")),
      laser_(std::make_unique<LaserModel>(config.laser, Rng(seed, "laser"))),
      odometry_(std::make_unique<WheelOdometry>(config.odometry, Rng(seed, "odometry"), robot_start)) {
  world_->MoveLegsTo(crowd_.States(), step_s_);  // creates the legs at their start positions
}

void Simulation::Command(const Twist& cmd) {
  const double now = time_s();
  robot_->Command(cmd, now);
  for (auto* o : observers_) o->OnCommand(now, cmd);
}

GroundTruth Simulation::Truth() const {
  GroundTruth t;
  t.stamp_s = time_s();
  t.robot_pose = robot_->pose();
  t.robot_velocity = robot_->velocity();
  t.laser_pose = t.robot_pose * config_.laser.laser_in_base;
  t.people = crowd_.States();
  t.contacts = world_->contacts();
  return t;
}

void Simulation::Step() {
  const double now = time_s();
  if (tick_ % odom_ticks_ == 0) {
    const Odometry odom = odometry_->Update(robot_->pose(), now);
    for (auto* o : observers_) o->OnOdometry(odom);
  }
  if (tick_ % scan_ticks_ == 0) {
    frame_.truth = Truth();
    laser_->Scan(*world_, frame_.truth.laser_pose, now, &frame_.scan, &frame_.labels);
    for (auto* o : observers_) o->OnScan(frame_);
  }
  crowd_.Step(now, step_s_, robot_->pose());
  world_->MoveLegsTo(crowd_.States(), step_s_);
  robot_->ApplyControl(now, step_s_);
  world_->Step(step_s_);
  ++tick_;
}

void Simulation::RunUntil(double t_s) {
  const auto end = static_cast<std::int64_t>(std::ceil(t_s / step_s_ - 1e-9));
  while (tick_ < end) Step();
}

}  // namespace mwf::sim
