// The simulator as a Runner source (core/runner/source.hpp): it steps the scenario to its duration
// and delivers its odometry (50 Hz) and scans (40 Hz) in closed loop — the follower's commands reach
// the simulated base — or drives the robot along the scenario's route by the scripted driver (the
// no-people ground-truth runs). Injected sensor faults drop events before the pipeline sees them;
// ground truth is kept here for evaluation sinks and never reaches the pipeline.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/runner/source.hpp"
#include "core/slam/slam.hpp"
#include "sim/engine/ground_truth.hpp"
#include "sim/engine/scripted_driver.hpp"
#include "sim/engine/sim_config.hpp"
#include "sim/engine/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::sim {

// A time interval [start_s, end_s) during which a sensor delivers nothing (fault injection:
// `parameters.faults.scan_dropouts: [[t0, t1], ...]`, likewise odom_dropouts).
struct Dropout {
  double start_s = 0.0;
  double end_s = 0.0;
};

struct FaultConfig {
  std::vector<Dropout> scan_dropouts;
  std::vector<Dropout> odom_dropouts;
  static bool Active(const std::vector<Dropout>& d, double t_s);
};

// What the simulated scanner is (resolution, mount), as SimSource::Info() states it.
runner::SourceInfo SimSourceInfo(const scenario::Scenario& scenario, const SimConfig& config);

class SimSource : public runner::Source, private SimObserver {
 public:
  // `scripted`: the scripted driver follows the scenario's robot route (and the run ends once it is
  // done); otherwise the robot takes Command()s (closed loop). The scenario must outlive the source.
  SimSource(const scenario::Scenario& scenario, const SimConfig& config, std::uint64_t seed, FaultConfig faults,
            bool scripted);

  // The simulation, to add recorders: they see every event after this source (Run adds the
  // scripted driver after them).
  Simulation& sim() { return sim_; }

  const runner::SourceInfo& Info() const override { return info_; }
  // To the scenario's duration; a scripted run also ends 1 s after its route is done.
  void Run(runner::EventHandler& handler) override;
  bool TakesCommands() const override { return !scripted_; }
  void Command(const Twist& cmd) override { sim_.Command(cmd); }

  // The frame being delivered (valid while a sink's OnScan runs) and the last truth of any scan.
  const ScanFrame* current_frame() const { return current_; }
  const std::optional<GroundTruth>& last_truth() const { return last_truth_; }
  // True base poses at every scan, in the frame of the first (the SLAM map frame), and that frame
  // in the world.
  const std::vector<slam::StampedPose>& truth_in_map() const { return truth_in_map_; }
  const Pose2& start_in_world() const { return start_in_world_; }
  // Why Run ended, and whether the route was completed (scripted: the driver is done; following:
  // the leader finished its route and the robot is within 3 m of it).
  const std::string& termination() const { return termination_; }
  bool route_completed() const { return route_completed_; }

 private:
  void OnOdometry(const Odometry& odom) override;
  void OnScan(const ScanFrame& frame) override;

  const scenario::Scenario& scenario_;
  SimConfig config_;
  FaultConfig faults_;
  bool scripted_;
  Simulation sim_;
  runner::SourceInfo info_;
  runner::EventHandler* handler_ = nullptr;
  const ScanFrame* current_ = nullptr;
  std::optional<GroundTruth> last_truth_;
  std::optional<Pose2> start_;
  Pose2 start_in_world_;
  std::vector<slam::StampedPose> truth_in_map_;
  std::string termination_;
  bool route_completed_ = false;
};

}  // namespace mwf::sim
