// YAML mirror of FollowerConfig (the `follow:` mapping of a scenario's parameters), validated here.
#pragma once

#include "core/config/yaml_reader.hpp"
#include "core/follow/follower.hpp"

namespace mwf::follow {

// Reads keys over the defaults in `c`; throws config::ConfigError naming the key on a bad value.
void LoadFollowerConfig(config::MapReader& r, FollowerConfig& c);

}  // namespace mwf::follow
