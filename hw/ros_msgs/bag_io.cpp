#include "hw/ros_msgs/bag_io.hpp"

#include "hw/ros_msgs/conversions.hpp"

namespace mwf::ros_msgs {
namespace {

// Throws unless `topic` exists in `bag` and every connection on it carries `type`.
void CheckTopic(const rosbag::BagReader& bag, const std::string& topic, const rosbag::MessageType& type) {
  bool found = false;
  for (const rosbag::Connection& c : bag.connections()) {
    if (c.topic != topic) continue;
    found = true;
    if (c.type.name != type.name || c.type.md5sum != type.md5sum) {
      throw rosbag::BagError(bag.path() + ": topic " + topic + " holds " + c.type.name + " [" + c.type.md5sum +
                             "], expected " + type.name + " [" + type.md5sum + "]");
    }
  }
  if (!found) {
    std::string topics;
    for (const std::string& t : bag.Topics()) topics += " " + t;
    throw rosbag::BagError(bag.path() + ": no topic " + topic + " (topics:" + topics + ")");
  }
}

// Runs decode on every message of `topic`, prefixing decode errors with file, topic and time.
template <typename F>
void Decode(const rosbag::BagReader& bag, const std::string& topic, const rosbag::MessageType& type, F&& f) {
  CheckTopic(bag, topic, type);
  bag.ForEach(
      [&](const rosbag::BagMessage& m) {
        try {
          f(m);
        } catch (const DecodeError& e) {
          throw DecodeError(bag.path() + ": " + topic + " message at t=" + std::to_string(m.time.sec) + "." +
                            std::to_string(m.time.nsec) + ": " + e.what());
        }
      },
      {topic});
}

template <typename T>
T DecodeAs(std::span<const std::uint8_t> d);
template <>
PoseArray DecodeAs<PoseArray>(std::span<const std::uint8_t> d) { return DecodePoseArray(d); }
template <>
TFMessage DecodeAs<TFMessage>(std::span<const std::uint8_t> d) { return DecodeTFMessage(d); }
template <>
TwistMsg DecodeAs<TwistMsg>(std::span<const std::uint8_t> d) { return DecodeTwist(d); }
template <>
OdometryMsg DecodeAs<OdometryMsg>(std::span<const std::uint8_t> d) { return DecodeOdometry(d); }
template <>
Person DecodeAs<Person>(std::span<const std::uint8_t> d) { return DecodePerson(d); }
template <>
PersonArray DecodeAs<PersonArray>(std::span<const std::uint8_t> d) { return DecodePersonArray(d); }
template <>
BeamLabels DecodeAs<BeamLabels>(std::span<const std::uint8_t> d) { return DecodeBeamLabels(d); }

template <typename T>
const rosbag::MessageType& TypeOf();
template <>
const rosbag::MessageType& TypeOf<PoseArray>() { return PoseArrayType(); }
template <>
const rosbag::MessageType& TypeOf<TFMessage>() { return TFMessageType(); }
template <>
const rosbag::MessageType& TypeOf<TwistMsg>() { return TwistType(); }
template <>
const rosbag::MessageType& TypeOf<OdometryMsg>() { return OdometryType(); }
template <>
const rosbag::MessageType& TypeOf<Person>() { return PersonType(); }
template <>
const rosbag::MessageType& TypeOf<PersonArray>() { return PersonArrayType(); }
template <>
const rosbag::MessageType& TypeOf<BeamLabels>() { return BeamLabelsType(); }

}  // namespace

void WriteLaserScan(rosbag::BagWriter& bag, const std::string& topic, const LaserScan& scan, std::uint32_t seq) {
  const Time t = Time::FromSec(scan.stamp_s);
  bag.Write(topic, LaserScanType(), t, EncodeLaserScan(scan, Header{seq, t, scan.frame_id}));
}

void WriteOdometry(rosbag::BagWriter& bag, const std::string& topic, const Odometry& odom,
                   const std::string& frame_id, const std::string& child_frame_id, std::uint32_t seq) {
  const OdometryMsg m = OdometryFromMwf(odom, frame_id, child_frame_id, seq);
  bag.Write(topic, OdometryType(), m.header.stamp, Encode(m));
}

void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const PoseArray& m) {
  bag.Write(topic, PoseArrayType(), time, Encode(m));
}
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const TFMessage& m) {
  bag.Write(topic, TFMessageType(), time, Encode(m));
}
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const TwistMsg& m) {
  bag.Write(topic, TwistType(), time, Encode(m));
}
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const OdometryMsg& m) {
  bag.Write(topic, OdometryType(), time, Encode(m));
}
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const Person& m) {
  bag.Write(topic, PersonType(), time, Encode(m));
}
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const PersonArray& m) {
  bag.Write(topic, PersonArrayType(), time, Encode(m));
}
void WriteMessage(rosbag::BagWriter& bag, const std::string& topic, Time time, const BeamLabels& m) {
  bag.Write(topic, BeamLabelsType(), time, Encode(m));
}

std::vector<LaserScan> ReadLaserScans(const rosbag::BagReader& bag, const std::string& topic) {
  std::vector<LaserScan> out;
  Decode(bag, topic, LaserScanType(), [&](const rosbag::BagMessage& m) { out.push_back(DecodeLaserScan(m.data)); });
  return out;
}

std::vector<Odometry> ReadOdometry(const rosbag::BagReader& bag, const std::string& topic) {
  std::vector<Odometry> out;
  Decode(bag, topic, OdometryType(),
         [&](const rosbag::BagMessage& m) { out.push_back(OdometryToMwf(DecodeOdometry(m.data))); });
  return out;
}

template <typename T>
std::vector<Stamped<T>> ReadTopic(const rosbag::BagReader& bag, const std::string& topic) {
  std::vector<Stamped<T>> out;
  Decode(bag, topic, TypeOf<T>(), [&](const rosbag::BagMessage& m) { out.push_back({m.time, DecodeAs<T>(m.data)}); });
  return out;
}

template std::vector<Stamped<PoseArray>> ReadTopic<PoseArray>(const rosbag::BagReader&, const std::string&);
template std::vector<Stamped<TFMessage>> ReadTopic<TFMessage>(const rosbag::BagReader&, const std::string&);
template std::vector<Stamped<TwistMsg>> ReadTopic<TwistMsg>(const rosbag::BagReader&, const std::string&);
template std::vector<Stamped<OdometryMsg>> ReadTopic<OdometryMsg>(const rosbag::BagReader&, const std::string&);
template std::vector<Stamped<Person>> ReadTopic<Person>(const rosbag::BagReader&, const std::string&);
template std::vector<Stamped<PersonArray>> ReadTopic<PersonArray>(const rosbag::BagReader&, const std::string&);
template std::vector<Stamped<BeamLabels>> ReadTopic<BeamLabels>(const rosbag::BagReader&, const std::string&);

}  // namespace mwf::ros_msgs
