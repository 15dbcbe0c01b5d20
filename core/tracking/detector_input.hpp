// Glue between the leg detector (core/perception) and the tracker: one scan's classified clusters
// become tracker input (paper II-A: legs drive the filters, non-leg clusters the free-space grid).
#pragma once

#include <vector>

#include "core/perception/leg_detector.hpp"
#include "core/tracking/tracker.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::tracking {

// Leg clusters (is_leg) → legs {centre, confidence}; the other classified clusters → weak (centre,
// confidence and their valid points); every valid point of the unclassified clusters →
// static_points (scan frame). Stamp from the scan; scan_in_odom as given.
TrackerInput MakeTrackerInput(const LaserScan& scan, const std::vector<perception::ClassifiedCluster>& clusters,
                              const Pose2& scan_in_odom = {});

// Detector + tracker for one scan: classifies, builds the input and updates the tracker. Returns
// whether the tracker accepted the scan. A scan whose header disagrees with its range count
// (CheckScanConsistency) is skipped and counted in *skipped_bad_scans (when given).
bool TrackScan(const perception::LegDetector& detector, Tracker& tracker, const LaserScan& scan,
               const Pose2& scan_in_odom = {}, std::size_t* skipped_bad_scans = nullptr);

}  // namespace mwf::tracking
