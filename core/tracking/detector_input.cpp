// Detector → tracker glue (paper II-A).
#include "core/tracking/detector_input.hpp"

#include "core/types/beam_directions.hpp"

namespace mwf::tracking {

TrackerInput MakeTrackerInput(const LaserScan& scan, const std::vector<perception::ClassifiedCluster>& clusters,
                              const Pose2& scan_in_odom) {
  TrackerInput in;
  in.stamp_s = scan.stamp_s;
  in.scan_in_odom = scan_in_odom;
  const int n = static_cast<int>(scan.size());
  const auto dirs = BeamDirections::Of(scan);
  for (const perception::ClassifiedCluster& c : clusters) {
    if (c.is_leg) {
      in.legs.push_back({c.centre, c.confidence});
      continue;
    }
    std::vector<Eigen::Vector2d>* points = &in.static_points;
    if (c.classified) {
      in.weak.push_back({{c.centre, c.confidence}, {}});
      points = &in.weak.back().points;
    }
    for (int i = std::max(0, c.first_beam); i <= c.last_beam && i < n; ++i)
      if (scan.IsValid(static_cast<std::size_t>(i))) points->push_back(dirs->Point(scan, static_cast<std::size_t>(i)));
  }
  return in;
}

bool TrackScan(const perception::LegDetector& detector, Tracker& tracker, const LaserScan& scan,
               const Pose2& scan_in_odom, std::size_t* skipped_bad_scans) {
  if (CheckScanConsistency(scan).has_value()) {
    if (skipped_bad_scans) ++*skipped_bad_scans;
    return false;
  }
  return tracker.Update(MakeTrackerInput(scan, detector.Classify(scan), scan_in_odom));
}

}  // namespace mwf::tracking
