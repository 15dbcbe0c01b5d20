// Running the leg detector + tracker over a ROS bag, and CLEAR-MOT scoring against a ground-truth
// people topic in the same bag (issue 3 "Evaluation"; `mwf track`, `mwf eval-tracking`).
#pragma once

#include <cstddef>
#include <limits>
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
  std::string odom_topic;        // nav_msgs/Odometry; empty = track in the scan frame
  std::string truth_topic;       // people with ids (leg_tracker/PersonArray, or the same without
                                 // header); empty = no scoring
  double min_angle_rad = -std::numeric_limits<double>::infinity();  // scoring sector, scan frame
  double max_angle_rad = std::numeric_limits<double>::infinity();
  tracking::TrackerConfig tracker;
  perception::PerceptionConfig perception;
  ClearMotConfig mot;
};

// The tracker state after one scan.
struct ScanFrame {
  double stamp_s = 0.0;
  Pose2 scan_in_odom;                       // identity without odometry
  bool accepted = false;                    // the tracker used this scan
  std::vector<PersonTrack> people_in_odom;  // tracking frame (odom, or scan frame without odometry)
};

// One ground-truth message and the scan it was scored against.
struct TruthFrame {
  std::size_t scan_index = 0;
  std::vector<MotObject> people_in_scan;  // all annotated people (before the sector cut)
};

struct BagRunResult {
  std::vector<LaserScan> scans;   // every decodable, consistent scan, in bag order
  std::vector<ScanFrame> frames;  // one per entry of `scans`
  std::vector<TruthFrame> truth;
  std::size_t bad_scans = 0;      // undecodable, or header inconsistent with the range count
  std::size_t truth_unmatched = 0;  // truth messages with no scan to belong to
  std::string model_path;         // the forest used
  tracking::TrackerStats tracker_stats;
  ClearMotResult mot;             // valid when a truth topic was given
  double mean_step_ms = 0.0;      // detector + tracker time per scan (wall clock)
};

// Decodes a people message with ids: leg_tracker/PersonArray (by md5) or a header-less array of
// {geometry_msgs/Pose pose, uint32 id}. *stamp_s gets the header stamp (0 when there is none).
// Throws std::runtime_error when the bytes fit neither layout.
std::vector<MotObject> DecodeTruthPeople(const rosbag::BagMessage& message, double* stamp_s);

// Reads the bag, runs detector + tracker on every scan of scan_topic (model: perception.model_path,
// or the shipped default for the scan's angular resolution) and, when truth_topic is set, scores
// every truth message: a message with a header stamp belongs to the scan of nearest stamp, one
// without to the last scan before it in the bag; positions are in that scan's frame; only people
// (true and tracked) whose bearing lies in [min_angle_rad, max_angle_rad] count. Throws
// std::runtime_error (naming file/topic) on a missing topic, an unreadable bag or model.
BagRunResult RunOnBag(const std::string& bag_path, const BagRunOptions& options);

// True when the bearing of p (scan frame) lies in [min_angle_rad, max_angle_rad].
bool InSector(const Eigen::Vector2d& p, double min_angle_rad, double max_angle_rad);

}  // namespace mwf::eval_tracking
