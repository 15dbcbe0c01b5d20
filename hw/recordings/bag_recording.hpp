// A ROS 1 bag as a recording for the Runner (core/runner/recording.hpp): the scans of one topic,
// the odometry of another interpolated at each scan's stamp (InterpolateOdometry over the whole
// bag), and the laser's mounting pose as the bag states it (the /tf or /tf_static chain from the
// odometry child frame to the scans' frame_id).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/runner/recording.hpp"
#include "core/types/pose2.hpp"
#include "hw/rosbag/bag_types.hpp"

namespace mwf::recordings {

struct BagRecordingOptions {
  std::string scan_topic = "/scan";  // sensor_msgs/LaserScan
  std::string odom_topic;            // nav_msgs/Odometry; "" = none (the recording has no odometry)
  std::string missing_odometry_hint;  // appended to the error when the odometry topic is missing
  // The scan frame on the odometry child frame, overriding the bag's /tf.
  std::optional<Pose2> laser_in_base;
  // Messages of other topics, in record order with the scans: each is handed to on_other with the
  // number of scans kept so far and whether the last scan record was dropped.
  std::vector<std::string> other_topics;
  std::function<void(const rosbag::BagMessage&, std::size_t scans_kept, bool last_scan_dropped)> on_other;
};

struct BagRecording {
  runner::Recording recording;
  std::size_t bad_scans = 0;     // undecodable, or header inconsistent with the range count (dropped)
  std::string odom_child_frame;  // of the first odometry message ("" without odometry)
};

// Reads the bag. With an odometry topic, the mount is options.laser_in_base, the identity when the
// odometry child frame is the scans' frame, else the /tf chain between them. Without one, it is
// options.laser_in_base or the identity (the base is the laser). Throws std::runtime_error naming
// the bag and topic on a missing topic (listing those it has), a bag without a usable scan, or a
// mount that /tf lacks, moves, or tilts the scan plane.
BagRecording LoadBagRecording(const std::string& path, const BagRecordingOptions& options);

}  // namespace mwf::recordings
