#include "core/runner/pipeline_config.hpp"

#include <stdexcept>
#include <utility>

#include "core/filter/people_filter.hpp"
#include "core/follow/follower_config.hpp"
#include "core/perception/perception_config.hpp"
#include "core/tracking/tracker_config.hpp"

namespace mwf::runner {

ModuleConfigs LoadPipelineConfig(config::MapReader& params, const SourceInfo& sensor, ModuleConfigs c,
                                 const std::optional<Pose2>& laser_in_base) {
  config::MapReader perception = params.Child("perception");
  c.pipeline.perception = perception::LoadPerceptionConfig(perception);
  if (sensor.angle_increment_rad != 0.0) perception::ChooseLegModel(c.pipeline.perception, sensor.angle_increment_rad);
  config::MapReader tracker = params.Child("tracker");
  c.pipeline.tracker = tracking::LoadTrackerConfig(tracker);
  config::MapReader filt = params.Child("filter");
  c.pipeline.filter = filter::LoadFilterConfig(filt);
  c.pipeline.laser_in_base = laser_in_base.value_or(sensor.laser_in_base);
  config::MapReader follow = params.Child("follow");
  follow::LoadFollowerConfig(follow, c.follow);
  slam::LoadSlamSections(params, c.slam);
  return c;
}

std::vector<config::Override> ModuleOverrides(const std::string& config_file, const std::string& slam_config_file,
                                              const std::string& backend, const std::vector<std::string>& set) {
  std::vector<config::Override> out;
  if (!config_file.empty()) out = config::OverridesFromFile(config_file);
  if (!slam_config_file.empty()) {
    if (backend == "none") throw std::invalid_argument("--slam-config needs a SLAM back end (--slam rbpf or graph)");
    for (config::Override& o : config::OverridesFromFile(slam_config_file, {backend})) out.push_back(std::move(o));
  }
  for (const std::string& arg : set) out.push_back(config::ParseOverride(arg));
  return out;
}

YAML::Node ToYaml(const ModuleConfigs& c) {
  YAML::Node n;
  n["perception"] = perception::ToYaml(c.pipeline.perception);
  n["tracker"] = tracking::ToYaml(c.pipeline.tracker);
  n["filter"] = filter::ToYaml(c.pipeline.filter);
  n["follow"] = follow::ToYaml(c.follow);
  n["rbpf"] = slam::rbpf::ToYaml(c.slam.rbpf);
  n["graph"] = slam::graph::ToYaml(c.slam.graph);
  return n;
}

YAML::Node MountToYaml(const Pose2& p) {
  YAML::Node mount(YAML::NodeType::Sequence);
  for (const double v : {p.x, p.y, p.theta}) mount.push_back(config::NumberNode(v));
  mount.SetStyle(YAML::EmitterStyle::Flow);
  return mount;
}

}  // namespace mwf::runner
