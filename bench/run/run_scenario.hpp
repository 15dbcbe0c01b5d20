// One simulated mapping-while-following run (paper Fig. 2 in closed loop): the simulator source
// (sim/engine/sim_source.hpp) drives the one Runner (core/runner) — detector → tracker → people
// filter → SLAM, and the follower (or, in the no-people ground-truth runs, the scripted driver) —
// with the run's metrics as a sink; ground truth goes to the metrics only.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/run/run_config.hpp"
#include "bench/run/run_metrics.hpp"
#include "bench/run/timed_slam.hpp"
#include "core/runner/sink.hpp"
#include "core/slam/slam.hpp"

namespace mwf::run {

// Optional consumers of a run: simulator observers (bag, paths) that see every simulated event, and
// sinks that see what the pipeline made of each scan (e.g. to record /scan_filtered, /people).
struct RunHooks {
  std::vector<sim::SimObserver*> observers;
  std::vector<runner::Sink*> sinks;
};

struct RunResult {
  std::unique_ptr<RunMetrics> metrics;
  std::unique_ptr<pipeline::Pipeline> pipeline;  // holds the SLAM back end (map, trajectory)
  std::vector<slam::StampedPose> truth_in_map;   // true base poses in the SLAM map frame (start = origin)
  std::vector<slam::StampedPose> odom_in_map;    // wheel odometry at the scans used (dead reckoning)
  Pose2 start_in_world;                          // the SLAM map frame in the world
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;                      // measured by the caller's clock hook
  double slam_finish_s = 0.0;
  SlamTiming slam_timing;                        // SLAM AddScan wall times (processed updates apart)
  bool route_completed = false;
  std::string termination;                       // why the run ended
};

// The SLAM back end the run's options and parameters ask for (nullptr for "none").
std::unique_ptr<slam::Slam> MakeRunSlam(const ResolvedRun& run);

// Runs the scenario to its duration (or until the route is done and the robot has stopped).
// `clock_s` returns wall-clock seconds for timings (the run's results never depend on it).
RunResult RunScenario(const ResolvedRun& run, const RunHooks& hooks, const std::function<double()>& clock_s);

}  // namespace mwf::run
