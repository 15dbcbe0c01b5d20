// Conversions between ROS message structs and mwf core types (planar: z = 0, yaw-only rotations).
#pragma once

#include <string>
#include <vector>

#include "core/types/motion.hpp"
#include "core/types/people.hpp"
#include "core/types/pose2.hpp"
#include "hw/ros_msgs/messages.hpp"

namespace mwf::ros_msgs {

// Rotation about z by yaw (rad).
Quaternion QuaternionFromYaw(double yaw);
// Yaw (rad, wrapped to (-pi, pi]) of a quaternion (its rotation projected on the plane).
double YawFromQuaternion(const Quaternion& q);
// Planar pose <-> geometry_msgs/Pose.
Pose PoseFromPose2(const Pose2& p);
Pose2 Pose2FromPose(const Pose& p);
// Body twist <-> geometry_msgs/Twist (linear.x = vx, linear.y = vy, angular.z = wz).
TwistMsg TwistFromMwf(const Twist& t);
Twist TwistToMwf(const TwistMsg& t);
// mwf odometry -> nav_msgs/Odometry with the given frames (covariances zero; stamp to nearest ns).
OdometryMsg OdometryFromMwf(const Odometry& odom, const std::string& frame_id = "odom",
                            const std::string& child_frame_id = "base_link", std::uint32_t seq = 0);
// nav_msgs/Odometry -> mwf odometry (stamp from header, planar pose and body twist).
Odometry OdometryToMwf(const OdometryMsg& msg);
// One tf transform: `child` placed at `pose` in `parent` at `stamp_s`.
TransformStamped TransformFromPose2(const Pose2& pose, double stamp_s, const std::string& parent,
                                    const std::string& child);
// Planar pose of a transform's child in its parent.
Pose2 Pose2FromTransform(const TransformStamped& t);
// Person tracks -> leg_tracker/PersonArray: position in the header's frame, orientation = heading of
// the velocity (identity when still), id kept.
PersonArray PersonArrayFromTracks(const std::vector<PersonTrack>& tracks, const Header& header);
// leg_tracker/PersonArray -> person tracks (position and id; velocity zero, covariance identity,
// confidence 1).
std::vector<PersonTrack> TracksFromPersonArray(const PersonArray& people);

}  // namespace mwf::ros_msgs
