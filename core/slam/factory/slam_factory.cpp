#include "core/slam/factory/slam_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/slam/graph/graph_slam.hpp"
#include "core/slam/rbpf/rbpf_slam.hpp"

namespace mwf::slam {

const std::vector<std::string>& SlamBackendNames() {
  static const std::vector<std::string> names = {"rbpf", "graph", "none"};
  return names;
}

void CheckSlamBackendName(const std::string& name) {
  const auto& n = SlamBackendNames();
  if (std::find(n.begin(), n.end(), name) != n.end()) return;
  std::string known;
  for (const std::string& k : n) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown SLAM back end '" + name + "'; known: " + known);
}

void LoadSlamSections(config::MapReader& params, SlamConfig& c) {
  config::MapReader rbpf = params.Child("rbpf");
  c.rbpf = rbpf::LoadRbpfConfig(rbpf, c.rbpf);
  config::MapReader graph = params.Child("graph");
  c.graph = graph::LoadGraphSlamConfig(graph);
}

void SetMapResolution(SlamConfig& c, double resolution_m) {
  if (!(resolution_m > 0.0)) throw config::ConfigError("map resolution must be > 0 m");
  c.rbpf.grid.resolution_m = resolution_m;
  c.graph.map_resolution_m = resolution_m;
  c.graph.submaps.resolution_m = resolution_m;
  c.graph.submaps.coarse_resolution_m = std::max(c.graph.submaps.coarse_resolution_m, resolution_m);
}

std::unique_ptr<Slam> MakeSlam(const SlamConfig& config, const Pose2& laser_in_base) {
  CheckSlamBackendName(config.backend);
  if (config.backend == "rbpf") {
    rbpf::RbpfConfig c = config.rbpf;
    c.laser_in_base = laser_in_base;
    return std::make_unique<rbpf::RbpfSlam>(c);
  }
  if (config.backend == "graph") {
    graph::GraphSlamConfig c = config.graph;
    c.laser_in_base = laser_in_base;
    graph::ValidateGraphSlamConfig(c);
    return MakeGraphSlam(c);  // deterministic: no seed
  }
  return nullptr;
}

}  // namespace mwf::slam
