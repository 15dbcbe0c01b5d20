// Registers the Cartographer-class graph SLAM back end as `--slam graph` (core/slam/graph).
#include <algorithm>
#include <string>

#include "bench/cli/slam_backends.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/slam/graph/graph_slam.hpp"

namespace mwf::cli {
namespace {

std::unique_ptr<slam::Slam> MakeGraphBackend(const SlamBackendOptions& o) {
  slam::graph::GraphSlamConfig c;
  if (!o.config_path.empty() || !o.overrides.empty()) {
    const config::Document d = BackendConfig(o);
    config::WithOverrideNames(o.overrides, "", [&] {
      config::MapReader r(d.root, d.file);
      c = slam::graph::LoadGraphSlamConfig(r);
    });
  }
  if (o.resolution_m) {
    // The exported map and the fine submap grids follow the requested resolution.
    c.map_resolution_m = *o.resolution_m;
    c.submaps.resolution_m = *o.resolution_m;
    c.submaps.coarse_resolution_m = std::max(c.submaps.coarse_resolution_m, *o.resolution_m);
  }
  if (o.laser_pose_on_base) c.laser_in_base = *o.laser_pose_on_base;
  // The command line's values are checked like the file's, the error naming the option as well.
  try {
    slam::graph::ValidateGraphSlamConfig(c);
  } catch (const config::ConfigError& e) {
    std::string note;
    if (o.resolution_m) note += "; --resolution sets map_resolution_m and submaps.resolution_m";
    if (o.laser_pose_on_base) note += "; --laser-pose sets laser_in_base";
    throw config::ConfigError(e.what() + note);
  }
  return slam::MakeGraphSlam(c);  // deterministic: the seed is not used
}

const SlamBackendRegistrar kGraph("graph", MakeGraphBackend);

}  // namespace
}  // namespace mwf::cli
