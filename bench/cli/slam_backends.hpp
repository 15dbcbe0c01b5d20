// SLAM back ends selectable by name (`--slam rbpf|graph`). A back end registers itself with one
// static SlamBackendRegistrar in a bench/cli/*.cpp file (rbpf's lives in cmd_slam.cpp), so adding a
// back end edits no existing file.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_override.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/slam/slam.hpp"
#include "core/types/pose2.hpp"

namespace mwf::cli {

// Settings shared by every back end; a back end applies them over its own defaults / config file.
struct SlamBackendOptions {
  std::string config_path;                // YAML config of the back end ("" = defaults)
  // `--set <back end>.KEY=VALUE` overrides, keys relative to the config's root (the back end's name
  // stripped), applied over the config file by BackendConfig().
  std::vector<config::Override> overrides;
  std::optional<double> resolution_m;     // overrides the map resolution
  std::optional<Pose2> laser_pose_on_base;  // overrides the laser mounting pose
  std::uint64_t seed = 1;                 // random seed
};

// The back end's configuration document: config_path's (or an empty mapping) with the overrides
// applied. Load it inside config::WithOverrideNames(options.overrides, "", …) so a message about an
// overridden key names the `--set` argument.
config::Document BackendConfig(const SlamBackendOptions& options);

using SlamBackendFactory = std::function<std::unique_ptr<slam::Slam>(const SlamBackendOptions&)>;

struct SlamBackendRegistrar {
  SlamBackendRegistrar(std::string name, SlamBackendFactory factory);
};

// Creates the back end `name`; throws std::invalid_argument listing the known names.
std::unique_ptr<slam::Slam> MakeSlamBackend(const std::string& name, const SlamBackendOptions& options);
// Registered back-end names, sorted.
std::vector<std::string> SlamBackendNames();

}  // namespace mwf::cli
