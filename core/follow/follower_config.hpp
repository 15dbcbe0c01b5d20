// YAML mirror of FollowerConfig (the `follow:` mapping of a scenario's parameters), validated here.
#pragma once

#include "core/config/yaml_reader.hpp"
#include "core/follow/follower.hpp"

namespace mwf::follow {

// Reads keys over the defaults in `c`; throws config::ConfigError naming the key on a bad value.
// The PIDs' output_min is not a key: 0 for linear_pid, -output_max for angular_pid; linear_pid's
// output_max is capped at max_linear_speed.
void LoadFollowerConfig(config::MapReader& r, FollowerConfig& c);

// The mappings LoadFollowerConfig reads, every key written: loading ToYaml(c) over the defaults
// gives c back (for c within the rules above; keys the loader does not read, such as the safety
// footprint, are not written). The parts are the `linear_pid` / `angular_pid`, `target` and `safety` mappings.
YAML::Node ToYaml(const FollowerConfig& c);
YAML::Node ToYaml(const PidGains& g);
YAML::Node ToYaml(const TargetSelectorConfig& c);
YAML::Node ToYaml(const SafetyConfig& c);

}  // namespace mwf::follow
