// `mwf run SCENARIO`: the full mapping-while-following run in simulation (paper Fig. 2): simulator →
// leg detector → tracker → people filter → SLAM, with the follower driving the robot behind the
// leader (or the scripted route in no-people runs). Writes the run folder and prints a summary.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "bench/cli/command.hpp"
#include "bench/cli/module_params.hpp"
#include "bench/render/scene_picture.hpp"
#include "bench/run/run_outputs.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/topics.hpp"
#include "sim/record/recorders.hpp"

namespace {

struct RunArgs {
  mwf::run::RunOptions o;
  std::string filter = "on";
  std::string drive = "auto";
  std::uint64_t seed = 0;
  bool no_bag = false;
  bool no_images = false;
  bool check = false;
  mwf::cli::ParamArgs params;
};

// What the robot made of each scan, into the run's bag: the filtered scan, tracked people and
// detected legs.
class PipelineBagSink : public mwf::runner::Sink {
 public:
  explicit PipelineBagSink(mwf::sim::BagRecorder& bag) : bag_(bag) {}
  void OnScan(const mwf::runner::ScanStep& step) override {
    namespace rm = mwf::ros_msgs;
    const mwf::pipeline::ScanResult& r = step.result;
    if (!r.used) return;
    rm::WriteLaserScan(bag_.writer(), rm::kScanFilteredTopic, r.filtered.scan);
    const rm::Time t = rm::Time::FromSec(step.scan.stamp_s);
    rm::Header odom_header;
    odom_header.stamp = t;
    odom_header.frame_id = "odom";
    rm::WriteMessage(bag_.writer(), rm::kPeopleTopic, t, rm::PersonArrayFromTracks(r.people, odom_header));
    rm::PoseArray legs;
    legs.header.stamp = t;
    legs.header.frame_id = step.scan.frame_id;
    for (const auto& cl : r.clusters)
      if (cl.is_leg) legs.poses.push_back(rm::PoseFromPose2(mwf::Pose2{cl.centre.x(), cl.centre.y(), 0.0}));
    rm::WriteMessage(bag_.writer(), rm::kLegsTopic, t, legs);
  }

 private:
  mwf::sim::BagRecorder& bag_;
};

double WallClockS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void Run(RunArgs& a, CLI::App* c) {
  if (c->count("--seed")) a.o.seed = a.seed;
  a.o.filter = a.filter == "on";
  a.o.drive = a.drive == "follow" ? mwf::run::Drive::kFollow
              : a.drive == "scripted" ? mwf::run::Drive::kScripted
                                      : mwf::run::Drive::kAuto;
  a.o.write_bag = !a.no_bag;
  a.o.write_images = !a.no_images;
  a.o.config = a.params.config;
  a.o.slam_config = a.params.slam_config;
  a.o.set = a.params.set;
  const mwf::run::ResolvedRun run = mwf::run::ResolveRun(a.o);
  if (a.check) {  // everything validated: show what the run would use, run nothing
    std::printf("%s\n", YAML::Dump(mwf::run::RunToYaml(run)).c_str());
    return;
  }
  const std::string partial = mwf::run::BeginRunFolder(run.out_dir);

  mwf::run::RunHooks hooks;
  std::unique_ptr<mwf::sim::BagRecorder> bag;
  std::unique_ptr<PipelineBagSink> bag_sink;
  mwf::sim::PathRecorder paths;
  hooks.observers.push_back(&paths);
  if (run.options.write_bag) {
    bag = std::make_unique<mwf::sim::BagRecorder>(partial + "/log.bag", run.sim.laser.laser_in_base);
    hooks.observers.push_back(bag.get());
    bag_sink = std::make_unique<PipelineBagSink>(*bag);
    hooks.sinks.push_back(bag_sink.get());
  }
  std::printf("mwf run: %s (%s, seed %llu), slam %s, filter %s, %s, %.0f s of sim time\n", run.scenario.name.c_str(),
              run.scenario.file.c_str(), static_cast<unsigned long long>(run.seed), run.options.slam.c_str(),
              run.options.filter ? "on" : "off", run.follow_enabled ? "following the leader" : "scripted route",
              run.scenario.duration_s);
  std::fflush(stdout);
  const mwf::run::RunResult result = mwf::run::RunScenario(run, hooks, WallClockS);
  if (bag) bag->Close();
  if (run.options.write_images) mwf::sim::DrawScenePicture(run.scenario, run.sim, paths, partial + "/scene.png");
  const mwf::run::RunSummary s = mwf::run::FinishRunFolder(run, result, partial);

  std::printf("  ended: %s after %.1f s sim in %.1f s wall (%.1fx real time)\n", result.termination.c_str(),
              result.sim_time_s, result.wall_time_s, s.real_time_factor);
  if (s.adnn_exact_cm >= 0)
    std::printf("  map ADNN vs exact geometry: %.2f cm (reverse %.2f cm)\n", s.adnn_exact_cm, s.adnn_exact_rev_cm);
  if (s.adnn_gt_cm >= 0) std::printf("  map ADNN vs no-people map: %.2f cm (reverse %.2f cm)\n", s.adnn_gt_cm, s.adnn_gt_rev_cm);
  if (!s.map_note.empty()) std::printf("  map ADNN: not computed, %s\n", s.map_note.c_str());
  if (s.ate_rmse_m >= 0) std::printf("  trajectory ATE (RMSE): %.3f m (odometry alone %.3f m)\n", s.ate_rmse_m, s.odom_ate_rmse_m);
  std::printf("  people filter: precision %.3f, recall %.3f; tracking MOTA %.3f\n", s.filter_precision, s.filter_recall,
              s.mota);
  if (run.follow_enabled) {
    const auto& f = result.metrics->follow();
    std::printf("  following: distance %.2f ± %.2f m (min %.2f), lost %.1f s, wrong-person switches %d, "
                "collisions %d, route %s\n",
                s.follow_distance_mean_m, s.follow_distance_std_m, f.target_distance_m.min, f.time_target_lost_s,
                f.wrong_person_switches, f.collisions_static + f.collisions_people,
                f.route_completed ? "completed" : "NOT completed");
  }
  std::printf("  wrote %s/ (%s)\n", run.out_dir.c_str(), mwf::run::RunFolderFiles(run).c_str());
}

const mwf::cli::Registrar kRun("run", [](CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* c = app.add_subcommand("run", "Mapping while following in simulation: sim → tracker → filter → SLAM (+ follower)");
  c->add_option("scenario", a->o.scenario_path, "Scenario YAML (worlds/scenarios/*.yaml)")->required();
  c->add_option("--slam", a->o.slam, "SLAM back end: rbpf (GMapping-class), graph (Cartographer-class) or none")
      ->capture_default_str();
  c->add_option("--filter", a->filter, "People filter before SLAM: on | off")->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  c->add_option("--drive", a->drive, "auto (follow when there is a leader) | follow | scripted")
      ->check(CLI::IsMember({"auto", "follow", "scripted"}))
      ->capture_default_str();
  c->add_option("--seed", a->seed, "Seed (default: the scenario's)");
  c->add_option("--out", a->o.out_dir, "Run folder (default out/<scenario>/<slam>-<filtered|raw>-s<seed>)");
  c->add_option("--gt-map", a->o.gt_map_yaml, "map.yaml of the no-people run: ADNN as in the paper");
  mwf::cli::AddParamOptions(c, a->params, true);
  c->add_flag("--no-bag", a->no_bag, "Do not write log.bag");
  c->add_flag("--check", a->check, "Validate the scenario and every module's parameters, print the resolved run.yaml, run nothing");
  c->add_flag("--no-images", a->no_images, "Do not render PNG images");
  c->callback([a, c] { Run(*a, c); });
});

}  // namespace
