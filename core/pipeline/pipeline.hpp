// The robot-side chain of the paper (Fig. 2) for one scan: leg detection → tracking → people filter
// → SLAM. Pure computation: the simulator, a bag replay or the robot driver feed it scans and
// odometry; ground truth never enters here.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/filter/people_filter.hpp"
#include "core/perception/leg_detector.hpp"
#include "core/pipeline/odometry_buffer.hpp"
#include "core/slam/slam.hpp"
#include "core/tracking/tracker.hpp"

namespace mwf::pipeline {

struct PipelineConfig {
  perception::PerceptionConfig perception;
  tracking::TrackerConfig tracker;
  filter::FilterConfig filter;
  // false: SLAM only — no detection, tracking or filtering; every scan goes to the back end with its
  // odometry as given (a NaN pose = missing, which the back ends recover from), as a plain SLAM run.
  bool track_people = true;
  bool filter_enabled = true;  // false: SLAM gets the raw scan (the paper's "without filtering")
  Pose2 laser_in_base;         // mounting pose of the scanner on the base
  double max_odom_extrapolation_s = 0.1;  // a scan whose odometry is older than this is skipped
};

// What one scan produced.
struct ScanResult {
  bool used = false;             // false: skipped (see `skip_reason`)
  const char* skip_reason = "";
  Odometry odom;                 // base pose in the odometry frame at the scan's stamp
  Pose2 scan_in_odom;            // laser frame in the odometry frame
  std::vector<perception::ClassifiedCluster> clusters;
  std::vector<PersonTrack> people;  // odometry frame
  filter::FilterResult filtered;    // the filtered scan and its removed beams (computed even when
                                    // filtering is off; SLAM then got the raw scan)
};

struct PipelineStats {
  std::uint64_t scans = 0;
  std::uint64_t skipped_inconsistent = 0;  // header disagrees with the range count
  std::uint64_t skipped_no_odometry = 0;   // no odometry at (or just before) the scan's stamp
  std::uint64_t skipped_time = 0;          // stamp not after the previous scan's
  std::uint64_t beams_removed = 0;
};

class Pipeline {
 public:
  // `slam` may be null (tracking and filtering only, e.g. `mwf track`).
  Pipeline(const PipelineConfig& config, perception::LegDetector detector, std::unique_ptr<slam::Slam> slam);
  // SLAM only (config.track_people must be false; throws std::invalid_argument otherwise).
  Pipeline(const PipelineConfig& config, std::unique_ptr<slam::Slam> slam);

  // Odometry of the base (any rate); out-of-order messages are dropped.
  void AddOdometry(const Odometry& odom) { odom_.Add(odom); }
  // Runs one scan through detection, tracking, filtering and SLAM. A scan that cannot be used is
  // skipped and counted, never half-processed. `odom_at_scan`: the base's odometry at the scan's
  // stamp as its source states it (used as given; a NaN pose = missing: skipped); null = interpolated
  // from the odometry messages (AddOdometry).
  ScanResult AddScan(const LaserScan& scan, const Odometry* odom_at_scan = nullptr);

  // Where a standing person is expected (the follower's lost target), or nullopt; used from the
  // next scan on (tracking::Tracker::SetExpectedPerson).
  void SetExpectedPerson(const std::optional<ExpectedPersonRegion>& region) { tracker_.SetExpectedPerson(region); }
  slam::Slam* slam() { return slam_.get(); }
  const tracking::Tracker& tracker() const { return tracker_; }
  const PipelineStats& stats() const { return stats_; }
  const PipelineConfig& config() const { return config_; }
  std::optional<double> last_scan_stamp() const { return last_scan_stamp_; }
  std::optional<double> last_odom_stamp() const { return odom_.LatestStamp(); }

 private:
  PipelineConfig config_;
  std::optional<perception::LegDetector> detector_;  // unset: SLAM only
  tracking::Tracker tracker_;
  std::unique_ptr<slam::Slam> slam_;
  OdometryBuffer odom_;
  PipelineStats stats_;
  std::optional<double> last_scan_stamp_;
};

}  // namespace mwf::pipeline
