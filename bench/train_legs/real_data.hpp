// Reading leg_tracker's labelled training bags (Leigh et al. 2015; ../shared/data/leg_tracker_training)
// into scans with leg labels, and building the real train / held-out sample sets for the leg forest.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/perception/leg_training.hpp"
#include "core/types/laser_scan.hpp"

namespace mwf::perception {

// A scan and the labelled leg positions (scan frame, m) that apply to it.
struct LabelledScan {
  LaserScan scan;
  std::vector<Eigen::Vector2d> legs;
};

// Scans on `scan_topic` of a positive bag, each with the latest PoseArray on `label_topic` recorded at
// or before it (as leg_tracker's trainer pairs them); scans before the first label set are skipped.
// Throws (naming the file) when the bag or a topic is missing or corrupt.
std::vector<LabelledScan> ReadLabelledBag(const std::string& path, const std::string& scan_topic = "/training_scan",
                                          const std::string& label_topic = "/leg_cluster_positions");
// Every LaserScan on `topic` of `path`.
std::vector<LaserScan> ReadScanTopic(const std::string& path, const std::string& topic);

// Real train / held-out split: positives from positive_{1,2,3,4,6,7}_extracted.bag except the held-out
// one; negatives from all three scan topics of negative_2.bag, the last `holdout_neg_fraction` of each
// topic's scans (in time) held out.
struct RealSplit {
  std::vector<LabelledSample> train, test;
  std::vector<LabelledScan> test_scans;  // the held-out positive bag (for per-label recall)
  std::string heldout_bag;
};
RealSplit BuildRealSplit(const std::string& dir, const PerceptionConfig& config, int heldout_positive = 7,
                         double holdout_neg_fraction = 0.25);

// Fraction of labelled legs in `scans` that have a detection within `radius_m`, and the detections
// per scan that match no label (unlabelled people may cause some), for a detector config + forest.
struct LabelRecall {
  long labels = 0, found = 0, detections = 0, unmatched = 0;
  double Recall() const { return labels ? double(found) / double(labels) : 0.0; }
};
LabelRecall MeasureLabelRecall(const std::vector<LabelledScan>& scans, const PerceptionConfig& config,
                               const LegForest& forest, double radius_m = 0.1);

}  // namespace mwf::perception
