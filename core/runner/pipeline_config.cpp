#include "core/runner/pipeline_config.hpp"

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

}  // namespace mwf::runner
