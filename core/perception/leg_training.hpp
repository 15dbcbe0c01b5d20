// Training-set extraction and evaluation for the leg forest (Leigh et al. 2015, leg_tracker's
// train_leg_detector): labelled clusters from real scans (labelled leg positions) and from simulated
// scans (per-beam labels). Pure computation: reading bags or running the simulator is the caller's job.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/perception/leg_forest.hpp"
#include "core/perception/perception_config.hpp"
#include "core/types/laser_scan.hpp"

namespace mwf::perception {

struct LabelledSample {
  FeatureVector features{};
  bool is_leg = false;
};

// Features of every cluster of `scan` (segmented with config's α, β) whose centre lies within the
// config's classification windows (ShouldClassify) — what the detector would classify. Labelled non-leg.
std::vector<LabelledSample> ClusterSamples(const LaserScan& scan, const PerceptionConfig& config);

// Clusters of `scan` whose centre is within `match_radius_m` of one of `leg_positions` (scan frame),
// labelled leg. Clusters near no position are unlabelled and skipped.
std::vector<LabelledSample> PositiveSamples(const LaserScan& scan, const std::vector<Eigen::Vector2d>& leg_positions,
                                            const PerceptionConfig& config, double match_radius_m = 0.1);

// Every cluster of `scan`, labelled leg when more than half of its beams have beam_is_leg set (the
// simulator's per-beam labels; one flag per beam). Throws std::invalid_argument on a size mismatch.
std::vector<LabelledSample> BeamLabelledSamples(const LaserScan& scan, const std::vector<bool>& beam_is_leg,
                                                const PerceptionConfig& config);

// Confusion counts of a classifier at threshold γ on labelled samples.
struct DetectionCounts {
  long true_pos = 0, false_pos = 0, false_neg = 0, true_neg = 0;
  double Precision() const { return true_pos + false_pos ? double(true_pos) / double(true_pos + false_pos) : 0.0; }
  double Recall() const { return true_pos + false_neg ? double(true_pos) / double(true_pos + false_neg) : 0.0; }
};

// Classifies each sample (leg when confidence ≥ min_confidence) and counts against its label.
DetectionCounts Evaluate(const LegForest& forest, const std::vector<LabelledSample>& samples, double min_confidence);

}  // namespace mwf::perception
