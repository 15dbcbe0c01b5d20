// The leg detector (paper Section II-A; Leigh et al. 2015): segment (α, β) → 17 features →
// random forest → clusters with confidence ≥ γ are legs.
#pragma once

#include <memory>
#include <vector>

#include "core/perception/leg_forest.hpp"
#include "core/perception/perception_config.hpp"
#include "core/perception/segmentation.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/people.hpp"

namespace mwf::perception {

// One classified cluster: its centre (sensor frame, m), forest confidence, whether it is a leg
// (confidence ≥ γ) and its first/last beam. Clusters outside [min, max]_cluster_range_m or wider
// than max_cluster_width_m get confidence 0 and are never legs.
struct ClassifiedCluster {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double confidence = 0.0;
  bool classified = false;  // inside the classification window (ShouldClassify); else confidence 0
  bool is_leg = false;      // classified with confidence ≥ γ
  int first_beam = 0;
  int last_beam = 0;
  int num_points = 0;
};

class LegDetector {
 public:
  // Uses a ready forest (no file access).
  LegDetector(const PerceptionConfig& config, LegForest forest);
  // Loads the forest from config.model_path; throws std::invalid_argument when it is empty (resolve it
  // with ChooseLegModel first) and std::runtime_error naming the file when it is missing or corrupt.
  explicit LegDetector(const PerceptionConfig& config);

  // Every cluster of `scan` (beam order) with its confidence: the tracker uses the non-leg ones for
  // free space. Empty and all-invalid scans give none; never NaN. Throws std::invalid_argument with
  // CheckScanConsistency's text when the header disagrees with the ranges (e.g. a NaN or zero
  // angle_increment, angle fields that give another beam count). Caches the beam directions of the
  // last scan geometry, so one detector must not be used from two threads at once.
  std::vector<ClassifiedCluster> Classify(const LaserScan& scan) const;
  // The leg detections of `scan` (sensor frame), in beam order.
  std::vector<LegDetection> Detect(const LaserScan& scan) const;

  const PerceptionConfig& config() const { return config_; }
  const LegForest& forest() const { return forest_; }

 private:
  PerceptionConfig config_;
  LegForest forest_;
  mutable std::shared_ptr<const BeamDirections> directions_;  // of the last scan's geometry
};

}  // namespace mwf::perception
