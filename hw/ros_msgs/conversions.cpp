#include "hw/ros_msgs/conversions.hpp"

#include <cmath>

namespace mwf::ros_msgs {

Quaternion QuaternionFromYaw(double yaw) { return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)}; }

double YawFromQuaternion(const Quaternion& q) {
  // Heading of the rotated x axis projected on the plane.
  return WrapAngle(std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)));
}

Pose PoseFromPose2(const Pose2& p) { return {{p.x, p.y, 0.0}, QuaternionFromYaw(p.theta)}; }

Pose2 Pose2FromPose(const Pose& p) { return {p.position.x, p.position.y, YawFromQuaternion(p.orientation)}; }

TwistMsg TwistFromMwf(const Twist& t) { return {{t.vx, t.vy, 0.0}, {0.0, 0.0, t.wz}}; }

Twist TwistToMwf(const TwistMsg& t) { return {t.linear.x, t.linear.y, t.angular.z}; }

OdometryMsg OdometryFromMwf(const Odometry& odom, const std::string& frame_id, const std::string& child_frame_id,
                            std::uint32_t seq) {
  OdometryMsg m;
  m.header = {seq, Time::FromSec(odom.stamp_s), frame_id};
  m.child_frame_id = child_frame_id;
  m.pose = PoseFromPose2(odom.pose);
  m.twist = TwistFromMwf(odom.twist);
  return m;
}

Odometry OdometryToMwf(const OdometryMsg& msg) {
  return {msg.header.stamp.ToSec(), Pose2FromPose(msg.pose), TwistToMwf(msg.twist)};
}

TransformStamped TransformFromPose2(const Pose2& pose, double stamp_s, const std::string& parent,
                                    const std::string& child) {
  TransformStamped t;
  t.header = {0, Time::FromSec(stamp_s), parent};
  t.child_frame_id = child;
  t.translation = {pose.x, pose.y, 0.0};
  t.rotation = QuaternionFromYaw(pose.theta);
  return t;
}

Pose2 Pose2FromTransform(const TransformStamped& t) {
  return {t.translation.x, t.translation.y, YawFromQuaternion(t.rotation)};
}

PersonArray PersonArrayFromTracks(const std::vector<PersonTrack>& tracks, const Header& header) {
  PersonArray a;
  a.header = header;
  for (const PersonTrack& t : tracks) {
    const bool moving = t.velocity.squaredNorm() > 0.0;
    const double heading = moving ? std::atan2(t.velocity.y(), t.velocity.x()) : 0.0;
    a.people.push_back({PoseFromPose2({t.position.x(), t.position.y(), heading}), t.id});
  }
  return a;
}

std::vector<PersonTrack> TracksFromPersonArray(const PersonArray& people) {
  std::vector<PersonTrack> out;
  for (const Person& p : people.people) {
    PersonTrack t;
    t.id = p.id;
    t.position = {p.pose.position.x, p.pose.position.y};
    t.confidence = 1.0;
    out.push_back(t);
  }
  return out;
}

}  // namespace mwf::ros_msgs
