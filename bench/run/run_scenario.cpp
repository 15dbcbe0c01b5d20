#include "bench/run/run_scenario.hpp"

#include "core/runner/runner.hpp"
#include "core/slam/factory/slam_factory.hpp"
#include "sim/engine/sim_source.hpp"

namespace mwf::run {

std::unique_ptr<slam::Slam> MakeRunSlam(const ResolvedRun& run) {
  return slam::MakeSlam(run.modules.slam, run.modules.pipeline.laser_in_base);
}

namespace {

// The run's metrics (with the truth the simulator source holds) and the odometry path.
class MetricsSink : public runner::Sink {
 public:
  MetricsSink(const sim::SimSource& source, RunMetrics& metrics, std::vector<slam::StampedPose>& odom_in_map)
      : source_(source), metrics_(metrics), odom_in_map_(odom_in_map) {}

  void OnScan(const runner::ScanStep& step) override {
    if (step.result.used) odom_in_map_.push_back({step.result.odom.stamp_s, step.result.odom.pose});
    metrics_.OnScan(*source_.current_frame(), step.result);
  }
  void OnControl(const runner::ControlStep& step) override {
    if (source_.last_truth()) metrics_.OnFollow(step.stamp_s, step.output, step.last_scan, *source_.last_truth());
  }

 private:
  const sim::SimSource& source_;
  RunMetrics& metrics_;
  std::vector<slam::StampedPose>& odom_in_map_;
};

}  // namespace

RunResult RunScenario(const ResolvedRun& run, const RunHooks& hooks, const std::function<double()>& clock_s) {
  const double t0 = clock_s();
  RunResult result;
  sim::SimSource source(run.scenario, run.sim, run.seed, run.faults, !run.follow_enabled);
  perception::LegDetector detector(run.modules.pipeline.perception);
  std::unique_ptr<slam::Slam> backend = MakeRunSlam(run);
  TimedSlam* timed = nullptr;
  if (backend) {
    auto t = std::make_unique<TimedSlam>(std::move(backend), clock_s);
    timed = t.get();
    backend = std::move(t);
  }
  result.pipeline = std::make_unique<pipeline::Pipeline>(run.modules.pipeline, std::move(detector), std::move(backend));
  result.metrics = std::make_unique<RunMetrics>(run.scenario.geometry, run.scenario.robot.footprint.length_m,
                                                run.scenario.robot.footprint.width_m);
  for (sim::SimObserver* o : hooks.observers) source.sim().AddObserver(o);
  runner::Runner runner(*result.pipeline,
                        run.follow_enabled ? std::optional<follow::FollowerConfig>(run.modules.follow) : std::nullopt);
  MetricsSink metrics(source, *result.metrics, result.odom_in_map);
  runner.AddSink(&metrics);
  for (runner::Sink* s : hooks.sinks) runner.AddSink(s);
  runner.Run(source);

  result.termination = source.termination();
  result.route_completed = source.route_completed();
  result.truth_in_map = source.truth_in_map();
  result.start_in_world = source.start_in_world();
  result.sim_time_s = source.sim().time_s();
  const int reacquisitions = runner.follower() ? runner.follower()->selector().reacquisitions() : 0;
  result.metrics->Finish(source.sim().Truth(), result.route_completed, reacquisitions);
  const double t_slam = clock_s();
  if (auto* s = result.pipeline->slam()) s->Finish();
  result.slam_finish_s = clock_s() - t_slam;
  if (timed) result.slam_timing = timed->timing();
  result.wall_time_s = clock_s() - t0;
  return result;
}

}  // namespace mwf::run
