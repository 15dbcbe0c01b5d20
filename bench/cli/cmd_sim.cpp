// `mwf sim SCENARIO [--seed N] [--out DIR]`: simulates a scenario with the robot on its scripted
// route and writes a run folder: run.yaml (resolved configuration and output summary), log.bag
// (ROS 1), log.carmen + log_541.carmen (CARMEN FLASER/ODOM/TRUEPOS, full and 0.5° resolution) and
// scene.png. Everything is written to a hidden sibling folder that is renamed into place only
// when the run succeeded, so a failed run leaves nothing that looks like a result.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/cli/command.hpp"
#include "bench/render/scene_picture.hpp"
#include "core/config/yaml_override.hpp"
#include "core/config/yaml_reader.hpp"
#include "sim/engine/output_hash.hpp"
#include "sim/engine/scripted_driver.hpp"
#include "sim/engine/simulation.hpp"
#include "sim/record/recorders.hpp"
#include "sim/scenario/geometry_query.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::cli {
namespace {

namespace fs = std::filesystem;

struct SimOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::vector<std::string> set;  // --set overrides of the simulator's parameter sections
};

// The simulator's configuration from the scenario with the `--set` overrides applied; only the
// simulator's own sections may be set here (the rest would be ignored, silently).
sim::SimConfig SimConfigWithOverrides(scenario::Scenario& sc, const std::vector<std::string>& set) {
  std::vector<config::Override> overrides;
  for (const std::string& arg : set) {
    overrides.push_back(config::ParseOverride(arg));
    const std::string& section = overrides.back().keys.front();
    if (std::find(sim::kSimParameterSections.begin(), sim::kSimParameterSections.end(), section) ==
        sim::kSimParameterSections.end())
      throw config::ConfigError("--set " + arg + ": mwf sim reads only the simulator's sections (sim, robot, laser, "
                                "odometry, driver); '" + section + "' is for mwf run");
    config::ApplyOverride(sc.parameters, overrides.back(), "parameters");
  }
  sim::SimConfig c;
  config::WithOverrideNames(overrides, "parameters", [&] { c = sim::SimConfigFor(sc); });
  return c;
}

YAML::Node RunYaml(const scenario::Scenario& sc, const sim::SimConfig& config, std::uint64_t seed,
                   const sim::Simulation& sim, const sim::OutputHash& hash, const sim::ScriptedDriver& driver) {
  YAML::Node n;
  n["mwf_version"] = "0.1";
  YAML::Node s = n["scenario"];
  s["name"] = sc.name;
  s["file"] = fs::absolute(sc.file).lexically_normal().string();
  s["world_file"] = fs::absolute(sc.world_file).lexically_normal().string();
  s["duration_s"] = sc.duration_s;
  s["seed"] = seed;
  s["scenario_seed"] = sc.seed;
  s["robot"]["type"] = scenario::RobotTypeName(sc.robot.type);
  s["robot"]["start"].push_back(sc.robot.start.x);
  s["robot"]["start"].push_back(sc.robot.start.y);
  s["robot"]["start"].push_back(sc.robot.start.theta);
  for (const auto& p : sc.people) s["people"].push_back(p.name);
  n["parameters"] = sim::SimConfigToYaml(config);
  if (sc.parameters.IsDefined() && !sc.parameters.IsNull()) n["scenario_parameters"] = sc.parameters;
  YAML::Node o = n["outputs"];
  o["scans"] = hash.scans();
  o["odometry"] = hash.odometry();
  char hex[32];
  std::snprintf(hex, sizeof hex, "0x%016llx", static_cast<unsigned long long>(hash.value()));
  o["output_hash"] = std::string(hex);
  o["robot_contacts_static"] = sim.world().contacts().static_begun;
  o["robot_contacts_people"] = sim.world().contacts().person_begun;
  o["route_completed"] = driver.Done();
  o["odometry_trans_scale"] = sim.odometry().trans_scale();
  o["odometry_drift_rad_per_m"] = sim.odometry().drift_rad_per_m();
  return n;
}

void RunSim(const SimOptions& opt) {
  scenario::Scenario sc = scenario::LoadScenario(opt.scenario);
  const sim::SimConfig config = SimConfigWithOverrides(sc, opt.set);
  const std::uint64_t seed = opt.seed.value_or(sc.seed);
  const fs::path out = opt.out.empty() ? fs::path("out") / sc.name / ("seed-" + std::to_string(seed)) : fs::path(opt.out);
  const fs::path final_dir = fs::absolute(out).lexically_normal();
  const fs::path tmp = final_dir.parent_path() / ("." + final_dir.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::create_directories(final_dir.parent_path());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    const auto t0 = std::chrono::steady_clock::now();
    sim::Simulation sim(sc, config, seed);
    sim::ScriptedDriver driver(sc.robot.route, sc.robot.start, config.robot, config.driver);
    driver.Attach(&sim);
    sim::BagRecorder bag((tmp / "log.bag").string(), config.laser.laser_in_base);
    const int decimate = config.laser.beam_count() > 1024 ? 2 : 1;
    sim::CarmenRecorder carmen((tmp / "log.carmen").string(), (tmp / "log_541.carmen").string(), decimate,
                               config.laser.laser_in_base);
    sim::PathRecorder paths;
    sim::OutputHash hash;
    for (sim::SimObserver* o : std::initializer_list<sim::SimObserver*>{&driver, &bag, &carmen, &paths, &hash})
      sim.AddObserver(o);
    sim.RunUntil(sc.duration_s);
    bag.Close();
    carmen.Close();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim::DrawScenePicture(sc, config, paths, (tmp / "scene.png").string());
    {
      std::ofstream f(tmp / "run.yaml");
      YAML::Emitter e;
      e << RunYaml(sc, config, seed, sim, hash, driver);
      f << "# mwf sim run: resolved configuration and output summary\n" << e.c_str() << "\n";
      if (!f) throw std::runtime_error("cannot write " + (tmp / "run.yaml").string());
    }
    // Move the finished folder into place (replacing an earlier run of the same name).
    if (fs::exists(final_dir)) fs::remove_all(final_dir);
    fs::rename(tmp, final_dir);
    std::printf("%s: %.1f s simulated in %.2f s (%.0fx real time), %ld scans, %ld odometry, hash 0x%016llx%s\n",
                final_dir.string().c_str(), sc.duration_s, wall_s, sc.duration_s / wall_s, hash.scans(),
                hash.odometry(), static_cast<unsigned long long>(hash.value()),
                driver.Done() ? "" : " (route not completed)");
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}

const Registrar kSim("sim", [](CLI::App& app) {
  auto opt = std::make_shared<SimOptions>();
  auto* c = app.add_subcommand("sim", "Simulate a scenario (scripted robot route) and write a run folder");
  c->add_option("scenario", opt->scenario, "Scenario file (worlds/scenarios/*.yaml)")->required();
  c->add_option("--seed", opt->seed, "Random seed (default: the scenario's seed)");
  c->add_option("--out", opt->out, "Run folder to write (default: out/<scenario>/seed-<seed>)");
  c->add_option("--set", opt->set,
                "Override a simulator parameter, SECTION.KEY=VALUE (repeatable; sections sim, robot, laser, "
                "odometry, driver), e.g. --set laser.resolution_deg=1.0 --set laser.rate_hz=10")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  c->callback([opt] { RunSim(*opt); });
});

}  // namespace
}  // namespace mwf::cli
