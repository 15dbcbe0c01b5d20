// Wire codecs of the messages in messages.hpp (ROS 1 serialisation: fields in definition order).
#include "hw/ros_msgs/messages.hpp"

#include <stdexcept>

namespace mwf::ros_msgs {
namespace {

void Put(RosWriter& w, const Header& h) {
  w.Put(h.seq);
  w.PutTime(h.stamp);
  w.PutString(h.frame_id);
}
void Put(RosWriter& w, const Vector3& v) {
  w.Put(v.x);
  w.Put(v.y);
  w.Put(v.z);
}
void Put(RosWriter& w, const Quaternion& q) {
  w.Put(q.x);
  w.Put(q.y);
  w.Put(q.z);
  w.Put(q.w);
}
void Put(RosWriter& w, const Pose& p) {
  Put(w, p.position);
  Put(w, p.orientation);
}
void Put(RosWriter& w, const Person& p) {
  Put(w, p.pose);
  w.Put(p.id);
}
void Put(RosWriter& w, const TwistMsg& t) {
  Put(w, t.linear);
  Put(w, t.angular);
}

Header GetHeader(RosReader& r) {
  Header h;
  h.seq = r.Get<std::uint32_t>("header.seq");
  h.stamp = r.GetTime("header.stamp");
  h.frame_id = r.GetString("header.frame_id");
  return h;
}
Vector3 GetVector3(RosReader& r, const char* field) {
  Vector3 v;
  v.x = r.Get<double>(field);
  v.y = r.Get<double>(field);
  v.z = r.Get<double>(field);
  return v;
}
Quaternion GetQuaternion(RosReader& r, const char* field) {
  Quaternion q;
  q.x = r.Get<double>(field);
  q.y = r.Get<double>(field);
  q.z = r.Get<double>(field);
  q.w = r.Get<double>(field);
  return q;
}
Pose GetPose(RosReader& r, const char* field) {
  Pose p;
  p.position = GetVector3(r, field);
  p.orientation = GetQuaternion(r, field);
  return p;
}
TwistMsg GetTwist(RosReader& r) {
  TwistMsg t;
  t.linear = GetVector3(r, "twist.linear");
  t.angular = GetVector3(r, "twist.angular");
  return t;
}

constexpr std::size_t kPoseBytes = 7 * 8;

// leg_tracker/Person fields; in_array names them "people[].pose" / "people[].id" in errors.
Person GetPerson(RosReader& r, bool in_array) {
  Person p;
  p.pose = GetPose(r, in_array ? "people[].pose" : "pose");
  p.id = r.Get<std::uint32_t>(in_array ? "people[].id" : "id");
  return p;
}

}  // namespace

Bytes Encode(const Header& m) {
  RosWriter w;
  Put(w, m);
  return w.Take();
}

Bytes Encode(const PoseArray& m) {
  RosWriter w;
  Put(w, m.header);
  w.PutLength(m.poses.size());
  for (const Pose& p : m.poses) Put(w, p);
  return w.Take();
}

Bytes Encode(const TFMessage& m) {
  RosWriter w;
  w.PutLength(m.transforms.size());
  for (const TransformStamped& t : m.transforms) {
    Put(w, t.header);
    w.PutString(t.child_frame_id);
    Put(w, t.translation);
    Put(w, t.rotation);
  }
  return w.Take();
}

Bytes Encode(const TwistMsg& m) {
  RosWriter w;
  Put(w, m);
  return w.Take();
}

Bytes Encode(const OdometryMsg& m) {
  RosWriter w;
  Put(w, m.header);
  w.PutString(m.child_frame_id);
  Put(w, m.pose);
  for (double c : m.pose_covariance) w.Put(c);
  Put(w, m.twist);
  for (double c : m.twist_covariance) w.Put(c);
  return w.Take();
}

Bytes Encode(const Person& m) {
  RosWriter w;
  Put(w, m);
  return w.Take();
}

Bytes Encode(const PersonArray& m) {
  RosWriter w;
  Put(w, m.header);
  w.PutLength(m.people.size());
  for (const Person& p : m.people) Put(w, p);
  return w.Take();
}

Bytes Encode(const BeamLabels& m) {
  if (m.person_id.size() != m.kind.size() || m.leg.size() != m.kind.size()) {
    throw std::invalid_argument("mwf_msgs/BeamLabels: kind, person_id and leg need one entry per beam");
  }
  RosWriter w;
  Put(w, m.header);
  w.PutLength(m.kind.size());
  for (std::uint8_t k : m.kind) w.Put(k);
  w.PutLength(m.person_id.size());
  for (std::uint32_t id : m.person_id) w.Put(id);
  w.PutLength(m.leg.size());
  for (std::int8_t l : m.leg) w.Put(l);
  return w.Take();
}

BeamLabels DecodeBeamLabels(std::span<const std::uint8_t> data) {
  RosReader r(data, "mwf_msgs/BeamLabels");
  BeamLabels m;
  m.header = GetHeader(r);
  m.kind.resize(r.GetLength("kind", 1));
  for (std::uint8_t& k : m.kind) k = r.Get<std::uint8_t>("kind[]");
  m.person_id.resize(r.GetLength("person_id", 4));
  for (std::uint32_t& id : m.person_id) id = r.Get<std::uint32_t>("person_id[]");
  m.leg.resize(r.GetLength("leg", 1));
  for (std::int8_t& l : m.leg) l = r.Get<std::int8_t>("leg[]");
  r.ExpectEnd();
  if (m.person_id.size() != m.kind.size() || m.leg.size() != m.kind.size()) {
    throw DecodeError("mwf_msgs/BeamLabels: kind, person_id and leg have " + std::to_string(m.kind.size()) + ", " +
                      std::to_string(m.person_id.size()) + " and " + std::to_string(m.leg.size()) + " entries");
  }
  return m;
}

Header DecodeHeader(std::span<const std::uint8_t> data) {
  RosReader r(data, "std_msgs/Header");
  Header h = GetHeader(r);
  r.ExpectEnd();
  return h;
}

PoseArray DecodePoseArray(std::span<const std::uint8_t> data) {
  RosReader r(data, "geometry_msgs/PoseArray");
  PoseArray m;
  m.header = GetHeader(r);
  m.poses.resize(r.GetLength("poses", kPoseBytes));
  for (Pose& p : m.poses) p = GetPose(r, "poses[]");
  r.ExpectEnd();
  return m;
}

TFMessage DecodeTFMessage(std::span<const std::uint8_t> data) {
  RosReader r(data, "tf2_msgs/TFMessage");
  TFMessage m;
  m.transforms.resize(r.GetLength("transforms", 4 + 8 + 4 + 4 + 7 * 8));
  for (TransformStamped& t : m.transforms) {
    t.header = GetHeader(r);
    t.child_frame_id = r.GetString("transforms[].child_frame_id");
    t.translation = GetVector3(r, "transforms[].transform.translation");
    t.rotation = GetQuaternion(r, "transforms[].transform.rotation");
  }
  r.ExpectEnd();
  return m;
}

TwistMsg DecodeTwist(std::span<const std::uint8_t> data) {
  RosReader r(data, "geometry_msgs/Twist");
  TwistMsg m = GetTwist(r);
  r.ExpectEnd();
  return m;
}

OdometryMsg DecodeOdometry(std::span<const std::uint8_t> data) {
  RosReader r(data, "nav_msgs/Odometry");
  OdometryMsg m;
  m.header = GetHeader(r);
  m.child_frame_id = r.GetString("child_frame_id");
  m.pose = GetPose(r, "pose.pose");
  for (double& c : m.pose_covariance) c = r.Get<double>("pose.covariance");
  m.twist = GetTwist(r);
  for (double& c : m.twist_covariance) c = r.Get<double>("twist.covariance");
  r.ExpectEnd();
  return m;
}

Person DecodePerson(std::span<const std::uint8_t> data) {
  RosReader r(data, "leg_tracker/Person");
  const Person m = GetPerson(r, false);
  r.ExpectEnd();
  return m;
}

std::vector<Person> DecodePeopleNoHeader(std::span<const std::uint8_t> data) {
  RosReader r(data, "people array without header");
  std::vector<Person> people(r.GetLength("people", kPoseBytes + 4));
  for (Person& p : people) p = GetPerson(r, true);
  r.ExpectEnd();
  return people;
}

PersonArray DecodePersonArray(std::span<const std::uint8_t> data) {
  RosReader r(data, "leg_tracker/PersonArray");
  PersonArray m;
  m.header = GetHeader(r);
  m.people.resize(r.GetLength("people", kPoseBytes + 4));
  for (Person& p : m.people) p = GetPerson(r, true);
  r.ExpectEnd();
  return m;
}

Bytes EncodeLaserScan(const LaserScan& scan, std::uint32_t seq) {
  return EncodeLaserScan(scan, Header{seq, Time::FromSec(scan.stamp_s), scan.frame_id});
}

Bytes EncodeLaserScan(const LaserScan& scan, const Header& header) {
  RosWriter w;
  Put(w, header);
  for (double v : {scan.angle_min, scan.angle_max, scan.angle_increment, scan.time_increment_s, scan.scan_time_s,
                   scan.range_min, scan.range_max}) {
    w.Put(static_cast<float>(v));
  }
  w.PutLength(scan.ranges.size());
  for (float r : scan.ranges) w.Put(r);
  w.PutLength(scan.intensities.size());
  for (float i : scan.intensities) w.Put(i);
  return w.Take();
}

LaserScan DecodeLaserScan(std::span<const std::uint8_t> data, Header* header) {
  RosReader r(data, "sensor_msgs/LaserScan");
  const Header h = GetHeader(r);
  LaserScan s;
  s.stamp_s = h.stamp.ToSec();
  s.frame_id = h.frame_id;
  s.angle_min = r.Get<float>("angle_min");
  s.angle_max = r.Get<float>("angle_max");
  s.angle_increment = r.Get<float>("angle_increment");
  s.time_increment_s = r.Get<float>("time_increment");
  s.scan_time_s = r.Get<float>("scan_time");
  s.range_min = r.Get<float>("range_min");
  s.range_max = r.Get<float>("range_max");
  s.ranges.resize(r.GetLength("ranges", 4));
  for (float& v : s.ranges) v = r.Get<float>("ranges[]");
  s.intensities.resize(r.GetLength("intensities", 4));
  for (float& v : s.intensities) v = r.Get<float>("intensities[]");
  r.ExpectEnd();
  if (header != nullptr) *header = h;
  return s;
}

}  // namespace mwf::ros_msgs
