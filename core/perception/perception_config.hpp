// Configuration of the leg detector (paper Section II-A, Table II; Leigh et al. 2015).
#pragma once

#include <string>

#include "core/config/yaml_reader.hpp"

namespace mwf::perception {

// Parameters of segmentation and classification. YAML mirror (all keys optional):
//   perception: {cluster_distance_m: 0.13, min_cluster_points: 3, min_confidence: 0.3,
//                model_path: "", min_cluster_range_m: 0.0, max_cluster_range_m: 10.0}
struct PerceptionConfig {
  double cluster_distance_m = 0.13;  // α: consecutive valid points closer than this join a cluster (m)
  int min_cluster_points = 3;        // β: clusters with fewer points are dropped
  double min_confidence = 0.3;       // γ: clusters whose forest vote fraction is ≥ this are legs
  // Forest model file; "" = the shipped default for the UTM-30LX at 0.25° (DefaultModelPath()).
  std::string model_path;
  double min_cluster_range_m = 0.0;   // clusters whose centre is nearer than this are not classified (m)
  double max_cluster_range_m = 10.0;  // ... or farther than this (m); leg_tracker's max_detect_distance
};

// Reads the keys above from `reader` (a mapping), validates them (α > 0, β ≥ 1, γ in [0, 1],
// 0 ≤ min range < max range) and rejects unknown keys. Throws config::ConfigError naming file:line:key.
PerceptionConfig LoadPerceptionConfig(config::MapReader& reader);

// Folder holding the shipped models (core/perception/models in the source tree).
std::string ModelDirectory();
// The shipped model best suited to a scanner of this angular resolution (rad/beam): the
// simulation+real combined model for fine scanners (≤ 0.3°, UTM-30LX), the real leg_tracker-data model
// for coarser ones (leg_tracker's 0.33–0.35° scanners).
std::string DefaultModelPath(double angle_increment_rad = 0.25 * 3.14159265358979323846 / 180.0);

}  // namespace mwf::perception
