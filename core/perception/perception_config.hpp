// Configuration of the leg detector (paper Section II-A, Table II; Leigh et al. 2015).
#pragma once

#include <string>

#include "core/config/yaml_reader.hpp"

namespace mwf::perception {

// Parameters of segmentation and classification. YAML mirror (all keys optional):
//   perception: {cluster_distance_m: 0.13, min_cluster_points: 3, min_confidence: 0.3,
//                model_path: "", min_cluster_range_m: 0.0, max_cluster_range_m: 10.0,
//                max_cluster_width_m: 1.0}
struct PerceptionConfig {
  double cluster_distance_m = 0.13;  // α: consecutive valid points closer than this join a cluster (m)
  int min_cluster_points = 3;        // β: clusters with fewer points are dropped
  double min_confidence = 0.3;       // γ: clusters whose forest vote fraction is ≥ this are legs
  // Forest model file; "" = the shipped model for the scanner's resolution, chosen by ChooseLegModel
  // when the run's scanner is known (every command does it; LegDetector needs a path).
  std::string model_path;
  double min_cluster_range_m = 0.0;   // clusters whose centre is nearer than this are not classified (m)
  double max_cluster_range_m = 10.0;  // ... or farther than this (m); leg_tracker's max_detect_distance
  // Clusters wider than this (first–last point, m) are never legs and are not classified (speed: long
  // wall segments would dominate the feature cost). Not in leg_tracker; a pair of legs is < 0.6 m.
  double max_cluster_width_m = 1.0;
  bool operator==(const PerceptionConfig&) const = default;
};

// Whether the detector classifies a cluster with this centre range and width (config's windows).
bool ShouldClassify(const PerceptionConfig& config, double centre_range_m, double width_m);

// Reads the keys above from `reader` (a mapping), validates them (α > 0, β ≥ 1, γ in [0, 1],
// 0 ≤ min range < max range, width > 0) and rejects unknown keys. Throws config::ConfigError naming file:line:key.
PerceptionConfig LoadPerceptionConfig(config::MapReader& reader);
// The mapping LoadPerceptionConfig reads, every key written: LoadPerceptionConfig(ToYaml(c)) == c.
YAML::Node ToYaml(const PerceptionConfig& c);

// Folder holding the shipped models (core/perception/models in the source tree).
std::string ModelDirectory();
// The shipped model best suited to a scanner of this angular resolution (rad/beam):
// models/legs_real.yml.gz at 0.3–0.45°/beam, where real labelled scans exist (leg_tracker's 0.35°
// scanners; on leg_tracker's real moving-robot benchmark it scores MOTA 11.3 % against 4.5 % for
// legs_combined); models/legs_combined.yml.gz (simulated UTM-30LX + real scans) at every other
// resolution, which at the tracker's defaults also finds people at 0.5 and 1°/beam (models/README.md).
std::string DefaultModelPath(double angle_increment_rad = 0.25 * 3.14159265358979323846 / 180.0);
// The one leg-model choice: config.model_path when given, else DefaultModelPath(angle_increment_rad)
// (angle_increment_rad 0 = not known: the UTM-30LX's 0.25°).
void ChooseLegModel(PerceptionConfig& config, double angle_increment_rad);

}  // namespace mwf::perception
