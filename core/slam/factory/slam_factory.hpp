// The one SLAM factory: every command makes its back end here, by name, from one SlamConfig loaded
// from the `rbpf:` and `graph:` sections of the module parameters (paper II-B: the GMapping-class
// "rbpf" and the Cartographer-class "graph"; "none" = tracking and filtering only).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"
#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/rbpf/rbpf_config.hpp"
#include "core/slam/slam.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam {

struct SlamConfig {
  std::string backend = "rbpf";  // one of SlamBackendNames()
  rbpf::RbpfConfig rbpf;
  graph::GraphSlamConfig graph;
};

// "rbpf", "graph", "none".
const std::vector<std::string>& SlamBackendNames();
// Throws std::invalid_argument naming the known back ends when `name` is none of them.
void CheckSlamBackendName(const std::string& name);

// Reads the optional `rbpf` and `graph` sections of `params` over `config`'s values (both sections
// are validated whichever back end is chosen, so a bad value is never kept silently).
void LoadSlamSections(config::MapReader& params, SlamConfig& config);

// The map resolution of both back ends (rbpf grid; graph map and fine submaps, coarse submaps at
// least as coarse); throws config::ConfigError for a value that is not > 0.
void SetMapResolution(SlamConfig& config, double resolution_m);

// Makes config.backend with the laser mounted at laser_in_base (the pipeline's, the one mounting
// pose of a run); nullptr for "none". Throws config::ConfigError on a config the back end rejects.
std::unique_ptr<Slam> MakeSlam(const SlamConfig& config, const Pose2& laser_in_base);

}  // namespace mwf::slam
