#include "core/pipeline/pipeline.hpp"

#include <cmath>
#include <stdexcept>

#include "core/tracking/detector_input.hpp"

namespace mwf::pipeline {

Pipeline::Pipeline(const PipelineConfig& config, perception::LegDetector detector, std::unique_ptr<slam::Slam> slam)
    : config_(config),
      detector_(std::move(detector)),
      tracker_(config.tracker),
      slam_(std::move(slam)),
      odom_(2.0, config.max_odom_extrapolation_s) {}

Pipeline::Pipeline(const PipelineConfig& config, std::unique_ptr<slam::Slam> slam)
    : config_(config), tracker_(config.tracker), slam_(std::move(slam)), odom_(2.0, config.max_odom_extrapolation_s) {
  if (config.track_people)
    throw std::invalid_argument("pipeline: tracking people needs a leg detector (or set track_people = false)");
}

namespace {

// The base's odometry at `stamp_s`: as the source states it, else interpolated from the messages.
std::optional<Odometry> OdometryAt(const OdometryBuffer& buffer, double stamp_s, const Odometry* stated) {
  return stated ? std::optional<Odometry>(*stated) : buffer.At(stamp_s);
}

}  // namespace

ScanResult Pipeline::AddScan(const LaserScan& scan, const Odometry* odom_at_scan) {
  ScanResult r;
  ++stats_.scans;
  if (!detector_) {  // SLAM only: the back end gets the scan and odometry as they are
    const std::optional<Odometry> odom = OdometryAt(odom_, scan.stamp_s, odom_at_scan);
    if (!odom) {
      ++stats_.skipped_no_odometry;
      r.skip_reason = "no odometry at the scan's stamp";
      return r;
    }
    r.used = true;
    r.odom = *odom;
    r.scan_in_odom = odom->pose * config_.laser_in_base;
    if (slam_) slam_->AddScan(scan, *odom);
    return r;
  }
  if (CheckScanConsistency(scan)) {
    ++stats_.skipped_inconsistent;
    r.skip_reason = "inconsistent scan header";
    return r;
  }
  if (last_scan_stamp_ && !(scan.stamp_s > *last_scan_stamp_)) {
    ++stats_.skipped_time;
    r.skip_reason = "scan stamp not after the previous one";
    return r;
  }
  std::optional<Odometry> odom = OdometryAt(odom_, scan.stamp_s, odom_at_scan);
  if (odom_at_scan && !IsFinite(odom_at_scan->pose)) odom.reset();  // stated as missing
  if (!odom) {
    ++stats_.skipped_no_odometry;
    r.skip_reason = "no odometry at the scan's stamp";
    return r;
  }
  last_scan_stamp_ = scan.stamp_s;
  r.used = true;
  r.odom = *odom;
  r.scan_in_odom = odom->pose * config_.laser_in_base;

  // Perception (II-A): clusters with forest confidences; legs are those at or above γ.
  r.clusters = detector_->Classify(scan);
  // Tracking (II-A) in the odometry frame: legs drive the filters, non-leg points the free-space grid.
  tracker_.Update(tracking::MakeTrackerInput(scan, r.clusters, r.scan_in_odom));
  r.people = tracker_.People();

  // People filter (II-B), then SLAM. The filter always runs (its removals are measured either
  // way); with filtering off SLAM gets the raw scan.
  std::vector<Eigen::Vector2d> legs_odom;
  for (const auto& leg : tracker_.Legs()) legs_odom.push_back(leg.filter.position());
  r.filtered = filter::FilterScan(scan, config_.filter, r.people, legs_odom, r.scan_in_odom);
  for (bool b : r.filtered.removed) stats_.beams_removed += b ? 1 : 0;
  const LaserScan& to_slam = config_.filter_enabled ? r.filtered.scan : scan;
  if (slam_) slam_->AddScan(to_slam, r.odom);
  return r;
}

}  // namespace mwf::pipeline
