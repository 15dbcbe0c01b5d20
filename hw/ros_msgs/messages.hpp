// ROS 1 messages mwf reads and writes, as plain structs with their wire codecs and bag types (name,
// real ROS md5sum, full definition). LaserScan is coded straight from/to mwf::LaserScan.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "hw/ros_msgs/ros_serialization.hpp"

namespace mwf::ros_msgs {

// std_msgs/Header.
struct Header {
  std::uint32_t seq = 0;
  Time stamp;
  std::string frame_id;
  friend bool operator==(const Header&, const Header&) = default;
};
// geometry_msgs/Vector3 and geometry_msgs/Point (same layout: three float64).
struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
  friend bool operator==(const Vector3&, const Vector3&) = default;
};
using Point = Vector3;
// geometry_msgs/Quaternion.
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};
// geometry_msgs/Pose.
struct Pose {
  Point position;
  Quaternion orientation;
  friend bool operator==(const Pose&, const Pose&) = default;
};
// geometry_msgs/PoseArray (the leg labels of leg_tracker's training bags, /truth/legs).
struct PoseArray {
  Header header;
  std::vector<Pose> poses;
  friend bool operator==(const PoseArray&, const PoseArray&) = default;
};
// geometry_msgs/TransformStamped.
struct TransformStamped {
  Header header;  // frame_id = parent frame
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
  friend bool operator==(const TransformStamped&, const TransformStamped&) = default;
};
// tf2_msgs/TFMessage.
struct TFMessage {
  std::vector<TransformStamped> transforms;
  friend bool operator==(const TFMessage&, const TFMessage&) = default;
};
// geometry_msgs/Twist.
struct TwistMsg {
  Vector3 linear, angular;
  friend bool operator==(const TwistMsg&, const TwistMsg&) = default;
};
// nav_msgs/Odometry (pose in header.frame_id, twist in child_frame_id; covariances row-major 6x6).
struct OdometryMsg {
  Header header;
  std::string child_frame_id;
  Pose pose;
  std::array<double, 36> pose_covariance{};
  TwistMsg twist;
  std::array<double, 36> twist_covariance{};
  friend bool operator==(const OdometryMsg&, const OdometryMsg&) = default;
};
// leg_tracker/Person.
struct Person {
  Pose pose;
  std::uint32_t id = 0;
  friend bool operator==(const Person&, const Person&) = default;
};
// leg_tracker/PersonArray (tracked people on /people, ground-truth people on /truth/people).
struct PersonArray {
  Header header;
  std::vector<Person> people;
  friend bool operator==(const PersonArray&, const PersonArray&) = default;
};

// mwf_msgs/BeamLabels: the simulator's per-beam ground truth of one scan (same header as the scan):
// kind[i] 0 nothing / 1 static structure / 2 person; person_id[i] (1-based, 0 = none); leg[i] 0 left,
// 1 right, -1 none. Definition: "Header header, uint8 NOTHING=0, uint8 STATIC=1, uint8 PERSON=2,
// uint8[] kind, uint32[] person_id, int8[] leg".
struct BeamLabels {
  Header header;
  std::vector<std::uint8_t> kind;
  std::vector<std::uint32_t> person_id;
  std::vector<std::int8_t> leg;
  friend bool operator==(const BeamLabels&, const BeamLabels&) = default;
};

// Bag types (name, real ROS md5sum, full definition text).
const rosbag::MessageType& HeaderType();       // std_msgs/Header
const rosbag::MessageType& LaserScanType();    // sensor_msgs/LaserScan
const rosbag::MessageType& PoseArrayType();    // geometry_msgs/PoseArray
const rosbag::MessageType& TFMessageType();    // tf2_msgs/TFMessage
const rosbag::MessageType& TwistType();        // geometry_msgs/Twist
const rosbag::MessageType& OdometryType();     // nav_msgs/Odometry
const rosbag::MessageType& PersonType();       // leg_tracker/Person (no header: the benchmark's truth)
const rosbag::MessageType& PersonArrayType();  // leg_tracker/PersonArray
const rosbag::MessageType& BeamLabelsType();   // mwf_msgs/BeamLabels

// Encoders: the ROS wire bytes of the message.
Bytes Encode(const Header& m);
Bytes Encode(const PoseArray& m);
Bytes Encode(const TFMessage& m);
Bytes Encode(const TwistMsg& m);
Bytes Encode(const OdometryMsg& m);
Bytes Encode(const Person& m);
Bytes Encode(const PersonArray& m);
Bytes Encode(const BeamLabels& m);  // throws std::invalid_argument unless the three arrays have one size

// Decoders: parse exactly one message filling all of `data`; throw DecodeError naming type, field
// and byte offset on short, over-long or inconsistent data (lengths are bounded by the bytes left).
Header DecodeHeader(std::span<const std::uint8_t> data);
PoseArray DecodePoseArray(std::span<const std::uint8_t> data);
TFMessage DecodeTFMessage(std::span<const std::uint8_t> data);
TwistMsg DecodeTwist(std::span<const std::uint8_t> data);
OdometryMsg DecodeOdometry(std::span<const std::uint8_t> data);
Person DecodePerson(std::span<const std::uint8_t> data);  // exactly 60 bytes: Pose (7 float64), uint32 id
PersonArray DecodePersonArray(std::span<const std::uint8_t> data);
// PersonArray's people without its header (uint32 count, then Person each), as some recorders write.
std::vector<Person> DecodePeopleNoHeader(std::span<const std::uint8_t> data);
BeamLabels DecodeBeamLabels(std::span<const std::uint8_t> data);  // also rejects arrays of unequal size

// sensor_msgs/LaserScan from an mwf scan: header seq = `seq`, stamp = scan.stamp_s (nearest ns),
// frame_id = scan.frame_id; angles, times and ranges narrowed to float32 as ROS stores them.
Bytes EncodeLaserScan(const LaserScan& scan, std::uint32_t seq = 0);
// The same with an explicit header (its stamp and frame_id win over the scan's), for exact re-encoding.
Bytes EncodeLaserScan(const LaserScan& scan, const Header& header);
// mwf scan from sensor_msgs/LaserScan bytes (stamp_s = header stamp); the exact header goes to
// *header when given. Throws DecodeError on malformed bytes (not on inconsistent angle fields:
// check those with CheckScanConsistency).
LaserScan DecodeLaserScan(std::span<const std::uint8_t> data, Header* header = nullptr);

}  // namespace mwf::ros_msgs
