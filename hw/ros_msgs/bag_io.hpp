// Typed helpers over BagReader / BagWriter for the messages of messages.hpp.
#pragma once

#include <string>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/rosbag/bag_reader.hpp"
#include "hw/rosbag/bag_writer.hpp"

namespace mwf::ros_msgs {

// A decoded message with the record time of the bag entry that held it.
template <typename T>
struct Stamped {
  Time time;
  T msg;
};

// Writes `scan` on `topic` as sensor_msgs/LaserScan, record time = scan stamp.
void WriteLaserScan(rosbag::BagWriter& bag, const std::string& topic, const LaserScan& scan,
                    std::uint32_t seq = 0);
// Writes `odom` as nav_msgs/Odometry (frames as given), record time = odom stamp.
void WriteOdometry(rosbag::BagWriter& bag, const std::string& topic, const Odometry& odom,
                   const std::string& frame_id = "odom", const std::string& child_frame_id = "base_link",
                   std::uint32_t seq = 0);
// Writes a ROS message struct with its type at record time `time`.
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const PoseArray& m);
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const TFMessage& m);
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const TwistMsg& m);
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const OdometryMsg& m);
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const Person& m);
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const PersonArray& m);
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const BeamLabels& m);

// Every sensor_msgs/LaserScan on `topic`, in time order. Throws rosbag::BagError when the topic is
// absent or has another type/md5, DecodeError (with the message's record time) on a bad message.
std::vector<LaserScan> ReadLaserScans(const rosbag::BagReader& bag, const std::string& topic);
// Every nav_msgs/Odometry on `topic` converted to mwf::Odometry, in time order.
std::vector<Odometry> ReadOdometry(const rosbag::BagReader& bag, const std::string& topic);
// Every message of type T on `topic` in time order, checked against T's type name and md5sum.
// T is one of PoseArray, TFMessage, TwistMsg, OdometryMsg, Person, PersonArray, BeamLabels.
template <typename T>
std::vector<Stamped<T>> ReadTopic(const rosbag::BagReader& bag, const std::string& topic);

}  // namespace mwf::ros_msgs
