// The default parameters of every module a scenario's `parameters:` sets for `mwf run` (sections
// perception, tracker, filter, follow, rbpf, graph), written by each module's ToYaml from its
// default-constructed config. worlds/params/defaults.yaml holds ModuleDefaultsText(); `mwf defaults`
// prints it, and tests/config/defaults_file_test.cpp fails when the file differs from it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace mwf::run {

// The command that regenerates worlds/params/defaults.yaml (from the source folder, after a build).
inline constexpr const char* kRegenerateDefaultsCommand = "build/bench/cli/mwf defaults > worlds/params/defaults.yaml";

// {perception: ..., tracker: ..., filter: ..., follow: ..., rbpf: ..., graph: ...}, in that order.
YAML::Node ModuleDefaults();

// ModuleDefaults() as the text of worlds/params/defaults.yaml: a header saying it is generated and
// how to regenerate it, one block per section, and comments on the keys whose default `mwf run`
// replaces (perception.model_path, rbpf.seed).
std::string ModuleDefaultsText();

}  // namespace mwf::run
