#include "sim/engine/sim_source.hpp"

#include <algorithm>
#include <utility>

namespace mwf::sim {

bool FaultConfig::Active(const std::vector<Dropout>& d, double t) {
  for (const Dropout& x : d)
    if (t >= x.start_s && t < x.end_s) return true;
  return false;
}

runner::SourceInfo SimSourceInfo(const scenario::Scenario& scenario, const SimConfig& config) {
  runner::SourceInfo info;
  info.kind = "simulation";
  info.name = scenario.file;
  info.laser_in_base = config.laser.laser_in_base;
  info.laser_in_base_source = "the simulated robot (laser.laser_in_base)";
  info.angle_increment_rad = config.laser.angle_increment_rad();
  return info;
}

SimSource::SimSource(const scenario::Scenario& scenario, const SimConfig& config, std::uint64_t seed,
                     FaultConfig faults, bool scripted)
    : scenario_(scenario),
      config_(config),
      faults_(std::move(faults)),
      scripted_(scripted),
      sim_(scenario, config, seed),
      info_(SimSourceInfo(scenario, config)) {
  sim_.AddObserver(this);
}

void SimSource::OnOdometry(const Odometry& odom) {
  if (FaultConfig::Active(faults_.odom_dropouts, odom.stamp_s)) return;
  if (handler_) handler_->OnOdometry(odom);
}

void SimSource::OnScan(const ScanFrame& frame) {
  const GroundTruth& t = frame.truth;
  if (!start_) {
    start_ = t.robot_pose;
    start_in_world_ = t.robot_pose;
  }
  truth_in_map_.push_back({t.stamp_s, start_->Inverse() * t.robot_pose});
  last_truth_ = t;
  if (FaultConfig::Active(faults_.scan_dropouts, frame.scan.stamp_s)) return;
  current_ = &frame;
  if (handler_) handler_->OnScan(frame.scan, nullptr);
  current_ = nullptr;
}

void SimSource::Run(runner::EventHandler& handler) {
  handler_ = &handler;
  std::unique_ptr<ScriptedDriver> driver;
  if (scripted_) {
    driver = std::make_unique<ScriptedDriver>(scenario_.robot.route, scenario_.robot.start, config_.robot, config_.driver);
    driver->Attach(&sim_);
    sim_.AddObserver(driver.get());
  }
  termination_ = "duration reached";
  while (sim_.time_s() < scenario_.duration_s) {
    sim_.RunUntil(std::min(scenario_.duration_s, sim_.time_s() + 1.0));
    if (driver && driver->Done()) {
      sim_.RunUntil(sim_.time_s() + 1.0);  // let the robot settle and a few more scans in
      termination_ = "scripted route completed";
      break;
    }
  }
  const GroundTruth truth = sim_.Truth();
  if (driver) {
    route_completed_ = driver->Done();
  } else {
    for (const auto& p : truth.people)
      if (p.role == agents::Role::kLeader)
        route_completed_ = p.finished && (p.position - truth.robot_pose.Translation()).norm() < 3.0;
  }
  handler_ = nullptr;
}

}  // namespace mwf::sim
