// Loading PerceptionConfig through core/config (DESIGN.md "Parameters").
#include "core/perception/perception_config.hpp"

#include <cmath>

namespace mwf::perception {

PerceptionConfig LoadPerceptionConfig(config::MapReader& reader) {
  PerceptionConfig c;
  reader.Optional("cluster_distance_m", c.cluster_distance_m);
  reader.Optional("min_cluster_points", c.min_cluster_points);
  reader.Optional("min_confidence", c.min_confidence);
  reader.Optional("model_path", c.model_path);
  reader.Optional("min_cluster_range_m", c.min_cluster_range_m);
  reader.Optional("max_cluster_range_m", c.max_cluster_range_m);
  reader.Optional("max_cluster_width_m", c.max_cluster_width_m);
  reader.Expect(std::isfinite(c.cluster_distance_m) && c.cluster_distance_m > 0.0, "cluster_distance_m",
                "a distance > 0 m");
  reader.Expect(c.min_cluster_points >= 1, "min_cluster_points", "a whole number >= 1");
  reader.Expect(c.min_confidence >= 0.0 && c.min_confidence <= 1.0, "min_confidence", "a fraction in [0, 1]");
  reader.Expect(std::isfinite(c.min_cluster_range_m) && c.min_cluster_range_m >= 0.0, "min_cluster_range_m",
                "a distance >= 0 m");
  reader.Expect(std::isfinite(c.max_cluster_range_m) && c.max_cluster_range_m > c.min_cluster_range_m,
                "max_cluster_range_m", "a distance greater than min_cluster_range_m");
  reader.Expect(std::isfinite(c.max_cluster_width_m) && c.max_cluster_width_m > 0.0, "max_cluster_width_m",
                "a width > 0 m");
  reader.Finish();
  return c;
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
