// The one loader of the robot-side modules' configuration, shared by every command (`mwf run` reads
// it from a scenario's `parameters:`, `mwf slam`, `mwf track` and `mwf eval-tracking` from
// `--config FILE` and `--set SECTION.KEY=VALUE`): sections perception, tracker, filter, follow, rbpf,
// graph (worlds/params/defaults.yaml lists every key with its default), plus what the source states
// about its scanner (the leg model for its resolution, its mounting pose).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_override.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/follow/follower.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/runner/source.hpp"
#include "core/slam/factory/slam_factory.hpp"

namespace mwf::runner {

struct ModuleConfigs {
  pipeline::PipelineConfig pipeline;
  slam::SlamConfig slam;
  follow::FollowerConfig follow;
};

// Reads the module sections of `params` over `defaults` (e.g. the follower's footprint of the robot,
// the run's seed in slam.rbpf.seed) — the caller reads any other section and calls params.Finish().
// The leg model is chosen for `sensor.angle_increment_rad` unless perception.model_path is given
// (perception::ChooseLegModel; an unknown resolution, 0, leaves it to the caller); the mount is
// `laser_in_base` when given (a command line override), else sensor.laser_in_base. Throws
// config::ConfigError naming file:line:key (or the --set argument).
ModuleConfigs LoadPipelineConfig(config::MapReader& params, const SourceInfo& sensor, ModuleConfigs defaults = {},
                                 const std::optional<Pose2>& laser_in_base = std::nullopt);

// The module parameters a command is given, as overrides in the order they apply: the values of
// `config_file` (module sections; "" = none), those of `slam_config_file` (the back end's keys alone)
// below `backend`, then every `--set` argument. Throws config::ConfigError naming the file or
// argument, std::invalid_argument for a slam_config_file with backend "none".
std::vector<config::Override> ModuleOverrides(const std::string& config_file, const std::string& slam_config_file,
                                              const std::string& backend, const std::vector<std::string>& set);

// The module sections as LoadPipelineConfig reads them, every value resolved (each module's ToYaml,
// the chosen leg model included): run.yaml records them, and loading them back gives the same
// configs. The mount is no section key: MountToYaml writes it beside them.
YAML::Node ToYaml(const ModuleConfigs& configs);
// The laser mount as run.yaml records it: [x, y, theta], each number in its shortest exact form.
YAML::Node MountToYaml(const Pose2& laser_in_base);

}  // namespace mwf::runner
