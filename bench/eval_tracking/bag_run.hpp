// Running the leg detector + tracker over a ROS bag, and CLEAR-MOT scoring against a ground-truth
// people topic in the same bag (issue 3 "Evaluation", issue 22; `mwf track`, `mwf eval-tracking`).
//
// Scoring protocol (leg_tracker_benchmarks, clear_mot/scripts/clear_mot.py):
//  * every scan is one frame, scored whether or not it has truth; its truth is every truth message
//    recorded after it and before the next scan (truth_frames.hpp), its hypotheses are the tracks
//    after the tracker has taken the scan (clear_mot.py reads /people_tracked from the same gap);
//    truth messages before the first scan belong to no frame;
//  * truth and tracks are compared in the scan (laser) frame: the tracker runs in the odometry frame
//    and its tracks are mapped back by scan_in_odom = odom_pose(t) ∘ laser_in_base (odometry
//    interpolated at the scan stamp by InterpolateOdometry; a scan outside the odometry is skipped
//    by the pipeline and scored with the tracks and pose of the scan before);
//  * only people whose bearing atan2(y, x) in the laser frame lies in [min_angle, max_angle] count,
//    truth and tracks alike (clear_mot.py: constrain_to_specific_angle, bounds inclusive);
//  * CLEAR-MOT rules of clear_mot.hpp (match < T = 0.75 m, switches both ways).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bench/eval_tracking/clear_mot.hpp"
#include "core/perception/perception_config.hpp"
#include "core/tracking/tracker.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"
#include "hw/rosbag/bag_types.hpp"

namespace mwf::eval_tracking {

struct BagRunOptions {
  std::string scan_topic;        // sensor_msgs/LaserScan
  std::string odom_topic;        // nav_msgs/Odometry; empty = laser odometry, or the scan frame
  // Without an odometry topic: the scans' own motion by scan-to-submap matching (the graph back
  // end's local SLAM, core/slam/graph/laser_odometry.hpp), so that the world stands still
  // in the tracking frame as it does with wheel odometry; false = track in the scan frame.
  bool laser_odometry = true;
  std::string truth_topic;       // people with ids (leg_tracker/Person, leg_tracker/PersonArray, or a
                                 // header-less array of Person); empty = no scoring
  // The scan frame on the odometry child frame; unset = from the bag's /tf (see RunOnBag).
  std::optional<Pose2> laser_in_base;
  double min_angle_rad = -std::numeric_limits<double>::infinity();  // scoring sector, scan frame
  double max_angle_rad = std::numeric_limits<double>::infinity();
  tracking::TrackerConfig tracker;
  perception::PerceptionConfig perception;
  ClearMotConfig mot;
};

// The tracker state after one scan.
struct ScanFrame {
  double stamp_s = 0.0;
  Pose2 scan_in_odom;                       // from odometry, laser odometry, or laser_in_base
  bool accepted = false;                    // the tracker used this scan
  std::vector<PersonTrack> people_in_odom;  // tracking frame (odom, or the base/scan frame without odometry)
};

// The truth annotated for one scan (all messages between it and the next scan).
struct TruthFrame {
  std::size_t scan_index = 0;
  std::vector<MotObject> people_in_scan;  // all annotated people (before the sector cut)
};

// The CLEAR-MOT events of one scored scan (objects and tracks inside the sector, laser frame).
struct ScoredFrame {
  std::size_t scan_index = 0;
  std::vector<MotEvent> events;
};

struct BagRunResult {
  std::vector<LaserScan> scans;   // every decodable, consistent scan, in bag order
  std::vector<ScanFrame> frames;  // one per entry of `scans`
  std::vector<TruthFrame> truth;  // annotated scans only, in scan order
  std::vector<ScoredFrame> scored;  // one per scan when a truth topic was given
  std::size_t bad_scans = 0;      // undecodable, or header inconsistent with the range count
  std::size_t truth_messages = 0;   // messages read on the truth topic
  std::size_t truth_unmatched = 0;  // truth messages with no scan to belong to
  std::size_t truth_after_bad_scan = 0;  // truth messages of a dropped (bad) scan, not scored
  std::string model_path;         // the forest used
  Pose2 laser_in_base;            // the mount used
  std::string mount_source;       // where it came from, for the user ("/tf: base_link -> left_laser ...")
  std::string tracking_frame;     // "odom", "laser odometry", "base" (a mount, no odometry) or "scan"
  tracking::TrackerStats tracker_stats;
  ClearMotResult mot;             // valid when a truth topic was given
  double mean_step_ms = 0.0;      // detector + tracker time per scan (wall clock)
};

// Decodes a people message with ids: leg_tracker/Person (by name or md5, or a message of exactly
// its 60 bytes), leg_tracker/PersonArray (by md5), a header-less array of {geometry_msgs/Pose pose,
// uint32 id}, or the PersonArray layout under another md5. *stamp_s gets the header stamp (unset for
// header-less layouts, and for a zero stamp). Throws std::runtime_error when the bytes fit no layout.
std::vector<MotObject> DecodeTruthPeople(const rosbag::BagMessage& message, std::optional<double>* stamp_s);

// Reads the bag (hw/recordings/bag_recording.hpp), runs detector + tracker through the one Runner
// (core/runner) on every scan of scan_topic (model: perception.model_path,
// or the shipped default for the scan's angular resolution) and, when truth_topic is set, scores
// every scan by the protocol above. With odom_topic, the laser mount is options.laser_in_base or else
// the /tf chain from the odometry child frame to the scan's frame_id (identity when they are one
// frame). Throws std::runtime_error (naming file/topic/frame) on a missing topic, an unreadable bag
// or model, truth that fits no layout, or a mount that is not in /tf (or moves, or tilts the scan
// plane) when no laser_in_base is given.
BagRunResult RunOnBag(const std::string& bag_path, const BagRunOptions& options);

// True when the bearing of p (scan frame) lies in [min_angle_rad, max_angle_rad].
bool InSector(const Eigen::Vector2d& p, double min_angle_rad, double max_angle_rad);

}  // namespace mwf::eval_tracking
