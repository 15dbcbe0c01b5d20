// Loading PerceptionConfig through core/config (DESIGN.md "Parameters").
#include "core/perception/perception_config.hpp"

#include <cmath>

namespace mwf::perception {

PerceptionConfig LoadPerceptionConfig(config::MapReader& reader) {
  PerceptionConfig c;
  reader.Read("cluster_distance_m", &c.cluster_distance_m, config::Greater(0.0));
  reader.Read("min_cluster_points", &c.min_cluster_points, config::AtLeast(1));
  reader.Read("min_confidence", &c.min_confidence, config::InRange(0.0, 1.0));
  reader.Read("model_path", &c.model_path);
  reader.Read("min_cluster_range_m", &c.min_cluster_range_m, config::AtLeast(0.0));
  reader.Read("max_cluster_range_m", &c.max_cluster_range_m);
  reader.Expect(c.max_cluster_range_m > c.min_cluster_range_m, "max_cluster_range_m",
                "a distance greater than min_cluster_range_m");
  reader.Read("max_cluster_width_m", &c.max_cluster_width_m, config::Greater(0.0));
  reader.Finish();
  return c;
}

YAML::Node ToYaml(const PerceptionConfig& c) {
  using config::NumberNode;
  YAML::Node n;
  n["cluster_distance_m"] = NumberNode(c.cluster_distance_m);
  n["min_cluster_points"] = c.min_cluster_points;
  n["min_confidence"] = NumberNode(c.min_confidence);
  n["model_path"] = c.model_path;
  n["min_cluster_range_m"] = NumberNode(c.min_cluster_range_m);
  n["max_cluster_range_m"] = NumberNode(c.max_cluster_range_m);
  n["max_cluster_width_m"] = NumberNode(c.max_cluster_width_m);
  return n;
}

bool ShouldClassify(const PerceptionConfig& config, double centre_range_m, double width_m) {
  return centre_range_m >= config.min_cluster_range_m && centre_range_m <= config.max_cluster_range_m &&
         width_m <= config.max_cluster_width_m;
}

std::string ModelDirectory() { return MWF_PERCEPTION_MODEL_DIR; }

std::string DefaultModelPath(double angle_increment_rad) {
  // models/README.md "Default model per resolution": legs_real where real labelled scans exist
  // (0.3–0.45°/beam, leg_tracker's scanners), legs_combined everywhere else.
  const double deg = std::abs(angle_increment_rad) * 180.0 / 3.14159265358979323846;
  if (deg > 0.3 && deg <= 0.45) return ModelDirectory() + "/legs_real.yml.gz";
  return ModelDirectory() + "/legs_combined.yml.gz";
}

void ChooseLegModel(PerceptionConfig& config, double angle_increment_rad) {
  if (!config.model_path.empty()) return;
  config.model_path = angle_increment_rad != 0.0 ? DefaultModelPath(angle_increment_rad) : DefaultModelPath();
}

}  // namespace mwf::perception
