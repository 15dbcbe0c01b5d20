#include "bench/run/run_scenario.hpp"

#include "bench/run/timed_slam.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/follow/follower.hpp"
#include "core/slam/graph/graph_slam.hpp"
#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/rbpf/rbpf_config.hpp"
#include "core/slam/rbpf/rbpf_slam.hpp"
#include "sim/engine/scripted_driver.hpp"
#include "sim/engine/simulation.hpp"

namespace mwf::run {
namespace {
std::unique_ptr<slam::Slam> MakeSlamOf(const ResolvedRun& run);
}  // namespace

std::unique_ptr<slam::Slam> MakeRunSlam(const ResolvedRun& run) {
  std::unique_ptr<slam::Slam> slam;
  config::WithOverrideNames(run.overrides, "parameters", [&] { slam = MakeSlamOf(run); });
  return slam;
}

namespace {

std::unique_ptr<slam::Slam> MakeSlamOf(const ResolvedRun& run) {
  const std::string& file = run.scenario.parameters_file.empty() ? run.scenario.file : run.scenario.parameters_file;
  if (run.options.slam == "rbpf") {
    config::MapReader r(run.slam_parameters, file, "parameters.rbpf");
    slam::rbpf::RbpfConfig defaults;
    defaults.laser_pose_on_base = run.sim.laser.mount;
    defaults.seed = run.seed;
    return std::make_unique<slam::rbpf::RbpfSlam>(slam::rbpf::LoadRbpfConfig(r, defaults));
  }
  if (run.options.slam == "graph") {
    config::MapReader r(run.slam_parameters, file, "parameters.graph");
    const bool mount_given = r.Has("laser_in_base");
    slam::graph::GraphSlamConfig c = slam::graph::LoadGraphSlamConfig(r);
    if (!mount_given) c.laser_in_base = run.sim.laser.mount;
    return slam::MakeGraphSlam(c);
  }
  return nullptr;
}

// Glue between the simulator and the robot-side modules; one instance per run.
class ClosedLoop : public sim::SimObserver {
 public:
  ClosedLoop(const ResolvedRun& run, sim::Simulation& sim, pipeline::Pipeline& pipe, RunMetrics& metrics,
             const RunHooks& hooks, RunResult& result)
      : run_(run), sim_(sim), pipe_(pipe), metrics_(metrics), hooks_(hooks), result_(result), follower_(run.follow) {}

  void OnOdometry(const Odometry& odom) override {
    if (FaultConfig::Active(run_.faults.odom_dropouts, odom.stamp_s)) return;
    pipe_.AddOdometry(odom);
    if (run_.follow_enabled) Control(odom);
  }

  void OnScan(const sim::ScanFrame& frame) override {
    const sim::GroundTruth& t = frame.truth;
    if (!start_) {
      start_ = t.robot_pose;
      result_.start_in_world = t.robot_pose;
    }
    result_.truth_in_map.push_back({t.stamp_s, start_->Inverse() * t.robot_pose});
    last_truth_ = t;
    if (FaultConfig::Active(run_.faults.scan_dropouts, frame.scan.stamp_s)) return;
    last_result_ = pipe_.AddScan(frame.scan);
    if (last_result_.used) result_.odom_in_map.push_back({last_result_.odom.stamp_s, last_result_.odom.pose});
    last_scan_ = frame.scan;
    metrics_.OnScan(frame, last_result_);
    if (hooks_.on_scan) hooks_.on_scan(frame, last_result_);
  }

  const follow::Follower& follower() const { return follower_; }

 private:
  // The follower at the odometry rate (50 Hz): it keeps commanding (stop) when scans go stale.
  void Control(const Odometry& odom) {
    const double now_s = odom.stamp_s;
    follow::FollowerInput in;
    in.now_s = now_s;
    in.robot_in_odom = odom.pose;
    in.last_scan_stamp_s = pipe_.last_scan_stamp();
    in.last_odom_stamp_s = pipe_.last_odom_stamp();
    // People are in the odometry frame, as of the last scan (at most one scan period old).
    if (last_result_.used) in.people = last_result_.people;
    in.raw_scan = last_scan_ ? &*last_scan_ : nullptr;
    in.laser_in_base = run_.pipeline.laser_in_base;
    const follow::FollowerOutput out = follower_.Update(in);
    sim_.Command(out.command);
    pipe_.SetExpectedPerson(follower_.selector().ExpectedRegion(now_s, odom.pose));
    if (last_truth_) metrics_.OnFollow(now_s, out, last_result_.used ? &last_result_ : nullptr, *last_truth_);
  }

  const ResolvedRun& run_;
  sim::Simulation& sim_;
  pipeline::Pipeline& pipe_;
  RunMetrics& metrics_;
  const RunHooks& hooks_;
  RunResult& result_;
  follow::Follower follower_;
  pipeline::ScanResult last_result_;
  std::optional<LaserScan> last_scan_;
  std::optional<sim::GroundTruth> last_truth_;
  std::optional<Pose2> start_;
};

}  // namespace

RunResult RunScenario(const ResolvedRun& run, const RunHooks& hooks, const std::function<double()>& clock_s) {
  const double t0 = clock_s();
  RunResult result;
  sim::Simulation sim(run.scenario, run.sim, run.seed);
  perception::LegDetector detector(run.pipeline.perception);
  std::unique_ptr<slam::Slam> backend = MakeRunSlam(run);
  TimedSlam* timed = nullptr;
  if (backend) {
    auto t = std::make_unique<TimedSlam>(std::move(backend), clock_s);
    timed = t.get();
    backend = std::move(t);
  }
  result.pipeline = std::make_unique<pipeline::Pipeline>(run.pipeline, std::move(detector), std::move(backend));
  result.metrics = std::make_unique<RunMetrics>(run.scenario.geometry, run.scenario.robot.footprint.length_m,
                                                run.scenario.robot.footprint.width_m);
  ClosedLoop loop(run, sim, *result.pipeline, *result.metrics, hooks, result);
  sim.AddObserver(&loop);
  for (sim::SimObserver* o : hooks.observers) sim.AddObserver(o);
  std::unique_ptr<sim::ScriptedDriver> driver;
  if (!run.follow_enabled) {
    driver = std::make_unique<sim::ScriptedDriver>(run.scenario.robot.route, run.scenario.robot.start, run.sim.robot,
                                                   run.sim.driver);
    driver->Attach(&sim);
    sim.AddObserver(driver.get());
  }
  // Run to the duration; a scripted run also ends once its route is done.
  result.termination = "duration reached";
  while (sim.time_s() < run.scenario.duration_s) {
    sim.RunUntil(std::min(run.scenario.duration_s, sim.time_s() + 1.0));
    if (driver && driver->Done()) {
      sim.RunUntil(sim.time_s() + 1.0);  // let the robot settle and a few more scans in
      result.termination = "scripted route completed";
      break;
    }
  }
  result.sim_time_s = sim.time_s();
  const sim::GroundTruth truth = sim.Truth();
  if (driver) {
    result.route_completed = driver->Done();
  } else {
    // Following: the leader finished its route and the robot is near it at the end.
    for (const auto& p : truth.people)
      if (p.role == agents::Role::kLeader)
        result.route_completed = p.finished && (p.position - truth.robot_pose.Translation()).norm() < 3.0;
  }
  result.metrics->Finish(truth, result.route_completed, loop.follower().selector().reacquisitions());
  const double t_slam = clock_s();
  if (auto* s = result.pipeline->slam()) s->Finish();
  result.slam_finish_s = clock_s() - t_slam;
  if (timed) result.slam_timing = timed->timing();
  result.wall_time_s = clock_s() - t0;
  return result;
}

}  // namespace mwf::run
