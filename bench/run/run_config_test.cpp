// ResolveRun's `--set` overrides (RunOptions::set) and back-end config file (RunOptions::slam_config):
// applied over the scenario's own parameters, recorded in run.yaml, and their errors name the
// argument or the file position before anything runs.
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

// run.yaml records every module's resolved values: given back as --config they resolve to the same
// configuration (nothing of the input is needed to rerun), and a changed value shows there.
TEST(RunConfig, RunYamlParametersAreTheResolvedValuesAndRerunAsAConfig) {
  const ResolvedRun r = ResolveRun(Options({"filter.zeta_m=0.41", "tracker.gate_m=0.3", "rbpf.particles=7"}));
  const YAML::Node y = RunToYaml(r);
  EXPECT_EQ(y["parameters"]["filter"]["zeta_m"].as<double>(), 0.41);
  EXPECT_EQ(y["parameters"]["tracker"]["gate_m"].as<double>(), 0.3);
  EXPECT_EQ(y["parameters"]["rbpf"]["particles"].as<int>(), 7);
  EXPECT_TRUE(y["parameters"]["graph"]["submaps"].IsMap()) << "the back end not chosen is recorded too";
  EXPECT_EQ(y["parameters"]["perception"]["model_path"].as<std::string>(), r.modules.pipeline.perception.model_path);
  const std::string file = ::testing::TempDir() + "/mwf_run_yaml_parameters.yaml";
  std::ofstream(file) << y["parameters"];
  RunOptions again = Options({});
  again.config = file;
  const YAML::Node y2 = RunToYaml(ResolveRun(again));
  EXPECT_EQ(YAML::Dump(y2["parameters"]), YAML::Dump(y["parameters"]));
}

TEST(RunConfig, SetOverridesModuleParameters) {
  const ResolvedRun base = ResolveRun(Options({}));
  const ResolvedRun r = ResolveRun(Options({"filter.zeta_m=0.5", "perception.cluster_distance_m=0.1",
                                            "laser.noise_near_bound_m=0.02", "rbpf.particles=12", "filter.zeta_m=0.45"}));
  EXPECT_EQ(r.modules.pipeline.filter.zeta_m, 0.45);  // the last of two wins
  EXPECT_NE(base.modules.pipeline.filter.zeta_m, 0.45);
  EXPECT_EQ(r.modules.pipeline.perception.cluster_distance_m, 0.1);
  EXPECT_EQ(r.sim.laser.noise_near_bound_m, 0.02);
  EXPECT_EQ(r.modules.slam.rbpf.particles, 12);
  // Untouched modules keep the scenario's values.
  EXPECT_EQ(r.modules.pipeline.tracker.delta_m, base.modules.pipeline.tracker.delta_m);
  const YAML::Node y = RunToYaml(r);
  EXPECT_EQ(y["parameters"]["filter"]["zeta_m"].as<double>(), 0.45);
  ASSERT_EQ(y["set"].size(), 5u);
  EXPECT_EQ(y["set"][0].as<std::string>(), "filter.zeta_m=0.5");
}

TEST(RunConfig, SetErrorsNameTheArgument) {
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"filter.zeta_m=wide"})); }),
            "--set filter.zeta_m=wide: key 'parameters.filter.zeta_m': expected a number, got 'wide'");
  EXPECT_EQ(ErrorOf([] { ResolveRun(Options({"tracker.delta_m=-1"})); }),
            "--set tracker.delta_m=-1: key 'parameters.tracker.delta_m': expected a number > 0, got '-1'");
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

// A file in a scratch folder of the running test (ctest runs tests in parallel processes).
std::string WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mwf_run_config_test" /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(RunConfig, SlamConfigFileGoesOverTheScenarioAndUnderSet) {
  RunOptions o = Options({"rbpf.particles=12"});
  o.slam_config = WriteFile("rbpf.yaml", "particles: 10\nlinear_update_m: 0.1\nmatcher: {sigma: 0.08}\n");
  const ResolvedRun r = ResolveRun(o);
  EXPECT_EQ(r.modules.slam.rbpf.particles, 12);  // --set wins
  EXPECT_EQ(r.modules.slam.rbpf.linear_update_m, 0.1);
  EXPECT_EQ(r.modules.slam.rbpf.matcher.sigma, 0.08);
  const YAML::Node y = RunToYaml(r);
  EXPECT_EQ(y["slam_config"].as<std::string>(), std::filesystem::absolute(o.slam_config).string());
  EXPECT_EQ(y["parameters"]["rbpf"]["linear_update_m"].as<double>(), 0.1);
  // For the graph back end the same file's keys go below parameters.graph.
  RunOptions g = Options({}, "graph");
  g.slam_config = WriteFile("graph.yaml", "submaps: {num_range_data: 35}\n");
  EXPECT_EQ(ResolveRun(g).modules.slam.graph.submaps.num_range_data, 35);
}

TEST(RunConfig, SlamConfigErrorsNameTheFilePosition) {
  RunOptions o = Options({});
  o.slam_config = WriteFile("bad_value.yaml", "linear_update_m: 0.1\nparticles: many\n");
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); }),
            o.slam_config + ":2:12: key 'parameters.rbpf.particles': expected a whole number, got 'many'");
  // A --set of the same key is the value in effect, and the one named.
  RunOptions both = Options({"rbpf.particles=x"});
  both.slam_config = WriteFile("good.yaml", "particles: 10\n");
  EXPECT_EQ(ErrorOf([&] { ResolveRun(both); }),
            "--set rbpf.particles=x: key 'parameters.rbpf.particles': expected a whole number, got 'x'");
  o.slam_config = WriteFile("bad_key.yaml", "matcher:\n  sigmaa: 0.1\n");
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); })
                .rfind(o.slam_config + ":2:11: key 'parameters.rbpf.matcher.sigmaa': unknown key", 0),
            0u);
  o.slam_config = WriteFile("no_value.yaml", "particles: 10\nmatcher:\n  # sigma: 0.1\n");
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); }),
            o.slam_config + ":2:1: key 'matcher': no value; give one, or remove the key (an empty section is {})");
  o.slam_config = WriteFile("dotted.yaml", "matcher.sigma: 0.1\n");
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); }), o.slam_config +
            ":1:1: expected a key name (no dots, not empty, not a list or mapping), got 'matcher.sigma'");
  o.slam_config = WriteFile("list.yaml", "- particles\n");
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); }), o.slam_config + ":1:1: expected a mapping of keys at the top");
  o.slam_config = "/nonexistent/rbpf.yaml";
  EXPECT_EQ(ErrorOf([&] { ResolveRun(o); }), "/nonexistent/rbpf.yaml: cannot open file");
  RunOptions none = Options({}, "none");
  none.slam_config = std::string(MWF_SOURCE_DIR) + "/worlds/params/rbpf_clearpath.yaml";
  EXPECT_EQ(ErrorOf([&] { ResolveRun(none); }), "--slam-config needs a SLAM back end (--slam rbpf or graph)");
}

// Every shipped back-end config (worlds/params/<slam>_*.yaml) validates for its back end.
TEST(RunConfig, ShippedSlamConfigsLoad) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MWF_SOURCE_DIR) + "/worlds/params")) {
    const std::string name = e.path().filename().string();
    const std::string slam = name.substr(0, name.find('_'));
    if (slam != "rbpf" && slam != "graph") continue;  // another module's file (tracker_paper.yaml)
    RunOptions o = Options({}, slam);
    o.slam_config = e.path().string();
    EXPECT_NO_THROW(ResolveRun(o)) << name;
    ++files;
  }
  EXPECT_GE(files, 1);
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
