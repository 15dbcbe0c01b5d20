// ResolveRun's `--set` overrides (RunOptions::set): applied over the scenario's own parameters,
// recorded in run.yaml, and their errors name the argument before anything runs.
#include "bench/run/run_config.hpp"

#include "bench/run/run_outputs.hpp"

#include <gtest/gtest.h>

#include "core/config/testing/error_of.hpp"

#include <filesystem>
#include <fstream>
#include <functional>

namespace mwf::run {
namespace {

RunOptions Options(std::vector<std::string> set, const std::string& slam = "rbpf") {
  RunOptions o;
  o.scenario_path = std::string(MWF_SOURCE_DIR) + "/worlds/scenarios/corridor_2_people.yaml";
  o.slam = slam;
  o.set = std::move(set);
  return o;
}

using config::testing::ErrorOf;

TEST(RunConfig, SetOverridesModuleParameters) {
  const ResolvedRun base = ResolveRun(Options({}));
  const ResolvedRun r = ResolveRun(Options({"filter.zeta_m=0.5", "perception.cluster_distance_m=0.1",
                                            "laser.noise_near_bound_m=0.02", "rbpf.particles=12", "filter.zeta_m=0.45"}));
  EXPECT_EQ(r.pipeline.filter.zeta_m, 0.45);  // the last of two wins
  EXPECT_NE(base.pipeline.filter.zeta_m, 0.45);
  EXPECT_EQ(r.pipeline.perception.cluster_distance_m, 0.1);
  EXPECT_EQ(r.sim.laser.noise_near_bound_m, 0.02);
  EXPECT_EQ(r.slam_parameters["particles"].as<int>(), 12);
  // Untouched modules keep the scenario's values.
  EXPECT_EQ(r.pipeline.tracker.delta_m, base.pipeline.tracker.delta_m);
  const YAML::Node y = RunToYaml(r);
  EXPECT_EQ(y["parameters"]["filter"]["zeta_m"].as<double>(), 0.45);
  ASSERT_EQ(y["set"].size(), 5u);
  EXPECT_EQ(y["set"][0].as<std::string>(), "filter.zeta_m=0.5");
}

TEST(RunConfig, SetErrorsNameTheArgument) {
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"filter.zeta_m=wide"})); }),
            "--set filter.zeta_m=wide: key 'parameters.filter.zeta_m': expected a number, got 'wide'");
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"tracker.delta_m=-1"})); }),
            "--set tracker.delta_m=-1: key 'parameters.tracker.delta_m': expected a positive number, got '-1'");
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"filtr.zeta_m=0.3"})).out_dir; }).rfind("--set filtr.zeta_m=0.3: key 'parameters.filtr': unknown key", 0),
            0u);
  // The back end's parameters are checked by ResolveRun too, before a run folder exists.
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"rbpf.particles=x"})); }),
            "--set rbpf.particles=x: key 'parameters.rbpf.particles': expected a whole number, got 'x'");
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"graph.submaps.resolution_m=x"}, "graph")); }).rfind("--set graph.submaps.resolution_m=x: key 'parameters.graph.submaps.resolution_m'", 0),
            0u);
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"filter"})); }), "--set filter: expected KEY.PATH=VALUE, e.g. filter.zeta_m=0.3");
  // So are those of the back end not chosen (they would be kept in run.yaml).
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"rbpf.particles=x"}, "graph")); }),
            "--set rbpf.particles=x: key 'parameters.rbpf.particles': expected a whole number, got 'x'");
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"rbpf.particles=x"}, "none")); }),
            "--set rbpf.particles=x: key 'parameters.rbpf.particles': expected a whole number, got 'x'");
}

// The "wrote ..." line of `mwf run` lists what the folder really holds.
TEST(RunOutputs, FolderFilesFollowTheOptions) {
  ResolvedRun r;
  r.options.slam = "rbpf";
  EXPECT_EQ(RunFolderFiles(r),
            "map.pgm map.yaml map.bt trajectory.tum trajectory_truth.tum overlay.png scene.png metrics.json run.yaml log.bag");
  r.options.write_images = false;
  r.options.write_bag = false;
  EXPECT_EQ(RunFolderFiles(r), "map.pgm map.yaml map.bt trajectory.tum trajectory_truth.tum metrics.json run.yaml");
  r.options.slam = "none";
  r.options.write_images = true;
  EXPECT_EQ(RunFolderFiles(r), "scene.png metrics.json run.yaml");
}

// A world within the coordinate bound but too spread out for the exact ground-truth map at the SLAM
// resolution is rejected by ResolveRun (so by `mwf run --check`), not after the whole run.
TEST(RunConfig, GroundTruthMapTooLargeIsRejectedBeforeTheRun) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / "mwf_run_config_test_far";
  std::filesystem::create_directories(d);
  std::ofstream(d / "room.yaml") << "name: room\nwalls:\n  - closed: true\n    points: [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]\n"
                                    "  - points: [[9e4, 0], [9e4, 1]]\n";
  std::ofstream(d / "s.yaml") << "world: room.yaml\nduration_s: 0.1\nrobot:\n  type: dingo-d\n  start: [2, 2, 0]\n";
  RunOptions o;
  o.scenario_path = (d / "s.yaml").string();
  const std::string e = ErrorOf<std::invalid_argument>([&] { ResolveRun(o); });
  EXPECT_NE(e.find((d / "room.yaml").string() + ": the ground-truth map of world 'room' would have"), std::string::npos)
      << e;
  o.slam = "none";  // no map, no ground-truth map
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); }), "");
}

}  // namespace
}  // namespace mwf::run
