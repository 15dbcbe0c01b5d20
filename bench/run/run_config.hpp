// Everything one `mwf run` needs, resolved from a scenario file, its `parameters` overrides and the
// command-line options, validated in one place (file:line:key errors from core/config).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_override.hpp"
#include "core/follow/follower.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/runner/pipeline_config.hpp"
#include "sim/engine/sim_config.hpp"
#include "sim/engine/sim_source.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::run {

enum class Drive { kAuto, kFollow, kScripted };  // auto: follow when the scenario has a leader

struct RunOptions {
  std::string scenario_path;
  std::string slam = "rbpf";            // rbpf | graph | none
  bool filter = true;                   // feed SLAM the filtered scan (else the raw one)
  std::optional<std::uint64_t> seed;    // overrides the scenario's seed
  std::string out_dir;                  // "" → out/<scenario>/<slam>-<filter|raw>-s<seed>
  Drive drive = Drive::kAuto;
  std::string gt_map_yaml;              // optional no-people map (the paper's ground truth)
  bool write_bag = true;
  bool write_images = true;
  // `--set SECTION.KEY=VALUE` overrides of the scenario's `parameters` (applied in order, after the
  // file's own and slam_config's), e.g. "filter.zeta_m=0.3" or "perception.cluster_distance_m=0.1".
  std::vector<std::string> set;
  // `--slam-config FILE`: a config of the back end (the keys of `parameters.<slam>`, the format of
  // `mwf slam --config`, e.g. worlds/params/rbpf_clearpath.yaml), applied over the scenario's own
  // and under `set`.
  std::string slam_config;
  // `--config FILE`: module sections (as in `parameters`), applied over the scenario's own, under
  // slam_config and set.
  std::string config;
};

using sim::Dropout;
using sim::FaultConfig;

struct ResolvedRun {
  RunOptions options;
  scenario::Scenario scenario;
  std::uint64_t seed = 1;
  sim::SimConfig sim;
  // The robot-side modules as every command resolves them (modules.slam.backend = options.slam).
  runner::ModuleConfigs modules;
  FaultConfig faults;
  // options.config's, options.slam_config's values and options.set, parsed (already in scenario.parameters)
  std::vector<config::Override> overrides;
  bool follow_enabled = false;
  std::string out_dir;
};

// Loads the scenario, applies options.slam_config and then options.set to its `parameters` and
// resolves every module's configuration (a value's error names the file position or `--set` argument
// it came from; --slam-config with --slam none is an error).
// Sections of `parameters`: sim, robot, laser, odometry, driver (the simulator),
// perception, tracker, filter, follow, rbpf, graph, faults; any other key is an error naming it (and
// the `--set` argument when it came from one). Also checks, before anything runs, that the exact
// ground-truth map of the world can be made at the SLAM map's resolution and that options.gt_map_yaml
// (when given) loads.
ResolvedRun ResolveRun(const RunOptions& options);

// The resolved run as YAML (run.yaml): options, seed, scenario file, the simulator's configuration,
// every module's resolved parameters (`parameters:`, the sections of a scenario's, each config's
// ToYaml) and the laser mount, and the `--set` arguments given (`set:`) — enough to rerun it exactly.
YAML::Node RunToYaml(const ResolvedRun& run);

}  // namespace mwf::run
