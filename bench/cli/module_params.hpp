// Module parameters on every command, the same way (`mwf run`, `slam`, `track`, `eval-tracking`):
// `--config FILE` (a YAML mapping of module sections: perception, tracker, filter, follow, rbpf,
// graph, as worlds/params/defaults.yaml lists them), `--slam-config FILE` (the chosen back end's
// keys alone, e.g. worlds/params/rbpf_clearpath.yaml) and `--set SECTION.KEY=VALUE` (repeatable),
// applied in that order. Values are checked by the modules' loaders (core/runner/pipeline_config.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_override.hpp"
#include "core/runner/pipeline_config.hpp"

namespace mwf::cli {

struct ParamArgs {
  std::string config;
  std::string slam_config;
  std::vector<std::string> set;
};

// Adds --config, --set and (with `slam_config`) --slam-config to the command.
void AddParamOptions(CLI::App* command, ParamArgs& args, bool slam_config);

// The overrides of `args` in order (runner::ModuleOverrides): the --config file's values,
// --slam-config's below `backend`, then every --set.
std::vector<config::Override> ParamOverrides(const ParamArgs& args, const std::string& backend);

// The module configs the overrides make (a mapping, "parameters" in messages), read by
// runner::LoadPipelineConfig for `sensor` (laser_in_base: a command-line mount); a section no module
// reads is an error. Messages name the --set argument or file position a value came from.
runner::ModuleConfigs LoadModuleConfigs(const std::vector<config::Override>& overrides, const runner::SourceInfo& sensor,
                                        const std::optional<Pose2>& laser_in_base = std::nullopt);

}  // namespace mwf::cli
