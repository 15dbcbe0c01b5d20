#include "bench/run/run_config.hpp"

#include <filesystem>
#include <utility>

#include "bench/eval/geometry_map.hpp"
#include "bench/export/map_io.hpp"
#include "bench/run/run_scenario.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/filter/people_filter.hpp"
#include "core/follow/follower_config.hpp"
#include "core/perception/perception_config.hpp"
#include "core/runner/pipeline_config.hpp"
#include "core/tracking/tracker_config.hpp"

namespace mwf::run {

namespace {

std::vector<Dropout> LoadDropouts(config::MapReader& r, const std::string& key) {
  std::vector<Dropout> out;
  const YAML::Node n = r.Node(key, false);
  if (!n.IsDefined() || n.IsNull()) return out;
  r.Expect(n.IsSequence(), key, "a list of [start_s, end_s] intervals");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto v = config::ConvertNode<std::vector<double>>(n[i], r.file(), r.KeyPath(key) + "[" + std::to_string(i) + "]");
    if (v.size() != 2 || !(v[0] >= 0.0) || !(v[1] > v[0]))
      throw config::ConfigError(config::Where(r.file(), n[i], r.KeyPath(key) + "[" + std::to_string(i) + "]") +
                                ": expected [start_s, end_s] with 0 <= start_s < end_s");
    out.push_back({v[0], v[1]});
  }
  return out;
}

std::string DefaultOutDir(const ResolvedRun& r) {
  return "out/" + r.scenario.name + "/" + r.options.slam + "-" + (r.options.filter ? "filtered" : "raw") + "-s" +
         std::to_string(r.seed);
}

bool HasLeader(const scenario::Scenario& s) {
  for (const auto& p : s.people)
    if (p.role == agents::Role::kLeader) return true;
  return false;
}

void ResolveModules(ResolvedRun& r);

}  // namespace

ResolvedRun ResolveRun(const RunOptions& options) {
  ResolvedRun r;
  r.options = options;
  if (options.slam != "rbpf" && options.slam != "graph" && options.slam != "none")
    throw std::invalid_argument("--slam must be rbpf, graph or none, got '" + options.slam + "'");
  r.scenario = scenario::LoadScenario(options.scenario_path);
  r.overrides = runner::ModuleOverrides(options.config, options.slam_config, options.slam, options.set);
  for (const config::Override& o : r.overrides) config::ApplyOverride(r.scenario.parameters, o, "parameters");
  r.seed = options.seed.value_or(r.scenario.seed);
  config::WithOverrideNames(r.overrides, "parameters", [&] { ResolveModules(r); });
  r.follow_enabled = options.drive == Drive::kFollow || (options.drive == Drive::kAuto && HasLeader(r.scenario));
  if (options.drive == Drive::kFollow && !HasLeader(r.scenario))
    throw std::invalid_argument(r.scenario.file + ": --drive follow needs a person with role leader");
  r.out_dir = options.out_dir.empty() ? DefaultOutDir(r) : options.out_dir;
  // Validates the back end's parameters now, before a run folder is made (maps start empty), and
  // that the exact ground-truth map at its resolution can be made (else the run fails only at its end).
  if (const std::unique_ptr<slam::Slam> slam = MakeRunSlam(r))
    eval::GeometryRasterExtent(r.scenario.geometry, slam->Map().resolution_m);
  if (!options.gt_map_yaml.empty()) exporter::LoadMap(options.gt_map_yaml);  // its errors now, not after the run
  return r;
}

namespace {

// The simulator's and robot modules' configurations from r.scenario.parameters.
void ResolveModules(ResolvedRun& r) {
  const RunOptions& options = r.options;
  r.sim = sim::SimConfigFor(r.scenario);

  const std::string& file = r.scenario.parameters_file.empty() ? r.scenario.file : r.scenario.parameters_file;
  config::MapReader params(r.scenario.parameters, file, "parameters");
  for (const char* k : sim::kSimParameterSections) params.Node(k, false);  // read by LoadSimConfig

  // The robot-side modules, as every command reads them; the follower's safety footprint is the
  // robot's and the run's seed seeds rbpf (unless the parameters say otherwise).
  runner::ModuleConfigs defaults;
  defaults.follow.safety.footprint_front_m = r.scenario.robot.footprint.length_m / 2.0;
  defaults.follow.safety.footprint_half_width_m = r.scenario.robot.footprint.width_m / 2.0;
  defaults.slam.rbpf.seed = r.seed;
  r.modules = runner::LoadPipelineConfig(params, sim::SimSourceInfo(r.scenario, r.sim), defaults);
  r.modules.pipeline.filter_enabled = options.filter;
  r.modules.slam.backend = options.slam;

  config::MapReader faults = params.Child("faults");
  r.faults.scan_dropouts = LoadDropouts(faults, "scan_dropouts");
  r.faults.odom_dropouts = LoadDropouts(faults, "odom_dropouts");
  faults.Finish();
  params.Finish();
}

}  // namespace

YAML::Node RunToYaml(const ResolvedRun& r) {
  YAML::Node y;
  y["scenario"] = std::filesystem::absolute(r.scenario.file).string();
  y["scenario_name"] = r.scenario.name;
  y["world"] = std::filesystem::absolute(r.scenario.world_file).string();
  y["seed"] = r.seed;
  y["slam"] = r.options.slam;
  y["filter"] = r.options.filter;
  y["drive"] = r.follow_enabled ? "follow" : "scripted";
  if (!r.options.gt_map_yaml.empty()) y["gt_map"] = r.options.gt_map_yaml;
  y["duration_s"] = r.scenario.duration_s;
  y["simulator"] = sim::SimConfigToYaml(r.sim);
  // Every module's resolved values (each config's ToYaml), not the patched input: usable as a
  // scenario's `parameters:` or `--config` file to rerun with exactly these values.
  YAML::Node params = runner::ToYaml(r.modules);
  YAML::Node faults;
  for (const auto& [key, list] : {std::pair{"scan_dropouts", &r.faults.scan_dropouts}, std::pair{"odom_dropouts", &r.faults.odom_dropouts}}) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const Dropout& d : *list) {
      YAML::Node one(YAML::NodeType::Sequence);
      one.push_back(d.start_s);
      one.push_back(d.end_s);
      one.SetStyle(YAML::EmitterStyle::Flow);
      seq.push_back(one);
    }
    faults[key] = seq;
  }
  params["faults"] = faults;
  y["parameters"] = params;
  y["laser_in_base"] = runner::MountToYaml(r.modules.pipeline.laser_in_base);
  if (!r.options.config.empty()) y["config"] = std::filesystem::absolute(r.options.config).string();
  if (!r.options.slam_config.empty()) y["slam_config"] = std::filesystem::absolute(r.options.slam_config).string();
  if (!r.options.set.empty()) {
    YAML::Node set(YAML::NodeType::Sequence);
    for (const std::string& arg : r.options.set) set.push_back(arg);
    y["set"] = set;
  }
  return y;
}

}  // namespace mwf::run
