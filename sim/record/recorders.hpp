// Observers that write a simulation's outputs: a ROS 1 bag (hw/rosbag), CARMEN logs (hw/carmen)
// and the true paths plus one labelled scan for the scene picture.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/pipeline/odometry_buffer.hpp"
#include "hw/carmen/carmen_log.hpp"
#include "hw/rosbag/bag_writer.hpp"
#include "sim/engine/ground_truth.hpp"

namespace mwf::sim {

// Writes /scan (sensor_msgs/LaserScan), /odom (nav_msgs/Odometry odom → base_link), /tf
// (odom → base_link per odometry, base_link → laser per scan), /cmd_vel, and ground truth:
// /truth/odom (map → base_link_truth with the true body twist), /truth/people, /truth/legs
// (hw/ros_msgs/topics.hpp). Record time = message stamp = sim time.
class BagRecorder : public SimObserver {
 public:
  // `mount` is the laser frame in the base frame.
  BagRecorder(const std::string& path, const Pose2& mount);
  void OnOdometry(const Odometry& odom) override;
  void OnScan(const ScanFrame& frame) override;
  void OnCommand(double stamp_s, const Twist& cmd) override;
  // Finishes the bag; throws on I/O failure.
  void Close() { bag_.Close(); }
  std::size_t message_count() const { return bag_.message_count(); }
  // The bag itself, for topics other components add (e.g. /scan_filtered, /people of a run).
  rosbag::BagWriter& writer() { return bag_; }

 private:
  rosbag::BagWriter bag_;
  Pose2 mount_;
  std::uint32_t scan_seq_ = 0, odom_seq_ = 0, truth_seq_ = 0;
};

// Writes CARMEN logs: PARAM robot_frontlaser_offset / _side_offset / _angular_offset (the mount), and
// per scan a TRUEPOS line (true base pose, odometry) and a FLASER line (laser pose = odometry pose ∘
// mount, odometry pose) with the odometry interpolated at the scan's stamp (pipeline::OdometryBuffer;
// a scan waits for the first odometry message at or after its stamp, so lines stay in time order),
// plus one ODOM line per odometry message. A scan still waiting at Close() takes the odometry
// extrapolated with the last twist (OdometryBuffer::At, at most 0.1 s; NaN poses when none). The
// full-resolution scan goes to `path`, and, when decimate > 1, every decimate-th beam to
// `decimated_path` (541 beams at 0.5° from the UTM-30LX's 1081, for OpenSLAM GMapping which takes at
// most 1024).
class CarmenRecorder : public SimObserver {
 public:
  CarmenRecorder(const std::string& path, const std::string& decimated_path, int decimate, const Pose2& mount);
  void OnOdometry(const Odometry& odom) override;
  void OnScan(const ScanFrame& frame) override;
  // Writes the waiting scans and closes both logs; throws carmen::CarmenError on I/O failure.
  void Close();

 private:
  struct PendingScan {
    LaserScan scan;
    Pose2 true_pose;
  };
  void Write(const PendingScan& s);
  carmen::CarmenWriter full_;
  std::unique_ptr<carmen::CarmenWriter> decimated_;
  int decimate_;
  Pose2 mount_;
  pipeline::OdometryBuffer odometry_;
  std::deque<PendingScan> pending_;  // scans newer than the newest odometry
};

// Keeps the robot's and people's true paths (one point per scan) and the scan with the most
// person-labelled beams (the first scan when none sees a person), for the scene picture.
class PathRecorder : public SimObserver {
 public:
  void OnScan(const ScanFrame& frame) override;

  std::vector<Pose2> robot_path;
  std::vector<std::vector<Eigen::Vector2d>> people_paths;  // by person index
  ScanFrame best_scan;
  int best_person_beams = -1;
};

}  // namespace mwf::sim
