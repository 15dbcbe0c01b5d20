// The leg detector pipeline (paper Section II-A; Leigh et al. 2015): segment → features → forest.
#include "core/perception/leg_detector.hpp"

#include <stdexcept>
#include <utility>

namespace mwf::perception {

LegDetector::LegDetector(const PerceptionConfig& config, LegForest forest)
    : config_(config), forest_(std::move(forest)) {}

LegDetector::LegDetector(const PerceptionConfig& config) : config_(config) {
  if (config.model_path.empty())
    throw std::invalid_argument(
        "leg detector: perception.model_path is empty; choose the model for the scanner with "
        "perception::ChooseLegModel (the shipped model for its angular resolution)");
  forest_.Load(config.model_path);
}

std::vector<ClassifiedCluster> LegDetector::Classify(const LaserScan& scan) const {
  std::vector<ClassifiedCluster> out;
  if (scan.ranges.empty()) return out;
  if (const auto error = CheckScanConsistency(scan)) throw std::invalid_argument("leg detector: bad scan: " + *error);
  if (!directions_ || !directions_->Matches(scan)) directions_ = BeamDirections::Of(scan);
  const std::vector<Cluster> clusters =
      SegmentScan(scan, config_.cluster_distance_m, config_.min_cluster_points, *directions_);
  out.reserve(clusters.size());
  for (const Cluster& c : clusters) {
    ClassifiedCluster cc;
    cc.centre = c.Centre();
    cc.first_beam = c.beams.front();
    cc.last_beam = c.beams.back();
    cc.num_points = c.size();
    if (ShouldClassify(config_, cc.centre.norm(), (c.points.back() - c.points.front()).norm())) {
      cc.classified = true;
      cc.confidence = forest_.Confidence(ComputeFeatures(c, scan));
      cc.is_leg = cc.confidence >= config_.min_confidence;
    }
    out.push_back(cc);
  }
  return out;
}

std::vector<LegDetection> LegDetector::Detect(const LaserScan& scan) const {
  std::vector<LegDetection> legs;
  for (const ClassifiedCluster& c : Classify(scan)) {
    if (c.is_leg) legs.push_back(LegDetection{c.centre, c.confidence});
  }
  return legs;
}

}  // namespace mwf::perception
