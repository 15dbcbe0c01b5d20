// Training-set extraction for the leg forest (Leigh et al. 2015, leg_tracker's train_leg_detector).
#include "core/perception/leg_training.hpp"

#include <stdexcept>

#include "core/perception/segmentation.hpp"

namespace mwf::perception {
namespace {

bool InRange(const Cluster& c, const PerceptionConfig& config) {
  return ShouldClassify(config, c.Centre().norm(), (c.points.back() - c.points.front()).norm());
}

}  // namespace

std::vector<LabelledSample> ClusterSamples(const LaserScan& scan, const PerceptionConfig& config) {
  std::vector<LabelledSample> out;
  for (const Cluster& c : SegmentScan(scan, config.cluster_distance_m, config.min_cluster_points)) {
    if (InRange(c, config)) out.push_back({ComputeFeatures(c, scan), false});
  }
  return out;
}

std::vector<LabelledSample> PositiveSamples(const LaserScan& scan, const std::vector<Eigen::Vector2d>& leg_positions,
                                            const PerceptionConfig& config, double match_radius_m) {
  std::vector<LabelledSample> out;
  if (leg_positions.empty()) return out;
  for (const Cluster& c : SegmentScan(scan, config.cluster_distance_m, config.min_cluster_points)) {
    if (!InRange(c, config)) continue;
    const Eigen::Vector2d centre = c.Centre();
    for (const auto& leg : leg_positions) {
      if ((leg - centre).norm() <= match_radius_m) {
        out.push_back({ComputeFeatures(c, scan), true});
        break;
      }
    }
  }
  return out;
}

std::vector<LabelledSample> BeamLabelledSamples(const LaserScan& scan, const std::vector<bool>& beam_is_leg,
                                                const PerceptionConfig& config) {
  if (beam_is_leg.size() != scan.size())
    throw std::invalid_argument("BeamLabelledSamples: " + std::to_string(beam_is_leg.size()) + " labels for " +
                                std::to_string(scan.size()) + " beams");
  std::vector<LabelledSample> out;
  for (const Cluster& c : SegmentScan(scan, config.cluster_distance_m, config.min_cluster_points)) {
    if (!InRange(c, config)) continue;
    int legs = 0;
    for (int b : c.beams) legs += beam_is_leg[static_cast<std::size_t>(b)] ? 1 : 0;
    out.push_back({ComputeFeatures(c, scan), 2 * legs > c.size()});
  }
  return out;
}

DetectionCounts Evaluate(const LegForest& forest, const std::vector<LabelledSample>& samples, double min_confidence) {
  DetectionCounts n;
  for (const LabelledSample& s : samples) {
    const bool said_leg = forest.Confidence(s.features) >= min_confidence;
    if (s.is_leg) {
      (said_leg ? n.true_pos : n.false_neg) += 1;
    } else {
      (said_leg ? n.false_pos : n.true_neg) += 1;
    }
  }
  return n;
}

}  // namespace mwf::perception
