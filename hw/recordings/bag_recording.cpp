#include "hw/recordings/bag_recording.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "core/types/odometry_interpolation.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/ros_msgs/ros_serialization.hpp"
#include "hw/ros_msgs/tf_tree.hpp"
#include "hw/rosbag/bag_reader.hpp"

namespace mwf::recordings {
namespace {

// A chain link may move this much over the bag and still count as a fixed mount.
constexpr double kMountShiftTolerance_m = 0.01;
constexpr double kMountTurnTolerance_rad = 0.0175;  // 1 degree
// The scan plane may tilt this much from the base's plane (a level mount is ~0).
constexpr double kMountTiltTolerance_rad = 0.2;

// The scan frame on the odometry child frame: the identity when both are one frame, else the /tf
// chain; *source says which.
Pose2 MountFromTf(const rosbag::BagReader& bag, const std::string& bag_path, const BagRecordingOptions& opt,
                  const std::string& base_frame, const std::string& scan_frame, std::string* source) {
  const std::string base = ros_msgs::NormalizeFrameId(base_frame), laser = ros_msgs::NormalizeFrameId(scan_frame);
  if (base == laser) {
    *source = "identity: the scans' frame '" + laser + "' is the child frame of " + opt.odom_topic;
    return {};
  }
  const ros_msgs::TfTree tree = ros_msgs::ReadTfTree(bag);
  const std::string hint = "; give the mount with --laser-pose X Y THETA_RAD (the scan frame on the base)";
  std::optional<ros_msgs::Mount> m;
  try {
    m = tree.FindMount(base, laser);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(bag_path + ": " + e.what() + hint);
  }
  if (!m) {
    std::string frames;
    for (const std::string& f : tree.Frames()) frames += " " + f;
    throw std::runtime_error(bag_path + ": no /tf or /tf_static chain from '" + base + "' (child frame of " +
                             opt.odom_topic + ") to '" + laser + "' (frame of " + opt.scan_topic + "); tf frames:" +
                             (frames.empty() ? std::string(" none") : frames) + hint);
  }
  if (m->max_shift_m > kMountShiftTolerance_m || m->max_turn_rad > kMountTurnTolerance_rad) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " moves in /tf (up to %.3f m and %.4f rad from its first value)", m->max_shift_m,
                  m->max_turn_rad);
    throw std::runtime_error(bag_path + ": the mount " + m->Describe() + buf + ": not a fixed mount" + hint);
  }
  if (m->tilt_rad > kMountTiltTolerance_rad) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " tilts the scan plane by %.3f rad from the base's plane", m->tilt_rad);
    throw std::runtime_error(bag_path + ": the mount " + m->Describe() + buf +
                             " (an upside-down or tilted laser is not supported)" + hint);
  }
  *source = "/tf: " + m->Describe();
  return m->pose;
}

}  // namespace

BagRecording LoadBagRecording(const std::string& path, const BagRecordingOptions& opt) {
  const rosbag::BagReader bag(path);
  auto require = [&](const std::string& topic, const std::string& what, const std::string& hint = "") {
    if (bag.FindConnection(topic) == nullptr) {
      std::string topics;
      for (const std::string& t : bag.Topics()) topics += (topics.empty() ? "" : ", ") + t;
      throw std::runtime_error(path + ": no topic '" + topic + "'" + (what.empty() ? "" : " for the " + what) +
                               " (the bag has: " + topics + ")" + hint);
    }
  };
  require(opt.scan_topic, "scan");
  for (const std::string& t : opt.other_topics) require(t, "");
  BagRecording out;
  runner::Recording& rec = out.recording;
  rec.info.kind = "rosbag";
  rec.info.name = path;
  std::vector<Odometry> odom;
  if (!opt.odom_topic.empty()) {
    require(opt.odom_topic, "odometry", opt.missing_odometry_hint);
    for (const auto& m : ros_msgs::ReadTopic<ros_msgs::OdometryMsg>(bag, opt.odom_topic)) {
      if (odom.empty()) out.odom_child_frame = m.msg.child_frame_id;
      odom.push_back(ros_msgs::OdometryToMwf(m.msg));
    }
    if (odom.empty()) throw std::runtime_error(path + ": no message on '" + opt.odom_topic + "'");
    std::stable_sort(odom.begin(), odom.end(), [](const Odometry& a, const Odometry& b) { return a.stamp_s < b.stamp_s; });
  }

  std::vector<std::string> topics = {opt.scan_topic};
  topics.insert(topics.end(), opt.other_topics.begin(), opt.other_topics.end());
  bool last_scan_dropped = false;
  bag.ForEach(
      [&](const rosbag::BagMessage& m) {
        if (m.topic() != opt.scan_topic) {
          if (opt.on_other) opt.on_other(m, rec.scans.size(), last_scan_dropped);
          return;
        }
        last_scan_dropped = true;
        try {
          LaserScan s = ros_msgs::DecodeLaserScan(m.data);
          if (CheckScanConsistency(s).has_value()) {
            ++out.bad_scans;
            return;
          }
          rec.scans.push_back(std::move(s));
          last_scan_dropped = false;
        } catch (const ros_msgs::DecodeError&) {
          ++out.bad_scans;
        }
      },
      topics);
  if (rec.scans.empty()) throw std::runtime_error(path + ": no usable scan on '" + opt.scan_topic + "'");
  rec.info.angle_increment_rad = rec.scans.front().angle_increment;

  if (opt.laser_in_base) {
    rec.info.laser_in_base = *opt.laser_in_base;
    rec.info.laser_in_base_source = odom.empty() ? "--laser-pose (given; no odometry)" : "--laser-pose (given)";
  } else if (!odom.empty()) {
    rec.info.laser_in_base = MountFromTf(bag, path, opt, out.odom_child_frame, rec.scans.front().frame_id,
                                         &rec.info.laser_in_base_source);
  } else {
    rec.info.laser_in_base_source = "none (no odometry)";
  }
  if (!odom.empty())
    for (const LaserScan& s : rec.scans) rec.odom_at_scan.push_back(InterpolateOdometry(odom, s.stamp_s));
  return out;
}

}  // namespace mwf::recordings
