// Plain data of the ROS bag format 2.0 (http://wiki.ros.org/Bags/Format/2.0): time, message type,
// connection and message, shared by BagReader and BagWriter.
#pragma once

#include <compare>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mwf::rosbag {

// ROS time: seconds and nanoseconds since an epoch (sim time starts at 0).
struct Time {
  std::uint32_t sec = 0;
  std::uint32_t nsec = 0;  // < 1e9

  // Seconds as a double (loses sub-microsecond precision for Unix-epoch stamps).
  double ToSec() const { return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec); }
  // Nearest nanosecond of s; throws std::invalid_argument for NaN, negative or > 2^32 s.
  static Time FromSec(double s);
  friend auto operator<=>(const Time&, const Time&) = default;
};

// A ROS message type as a bag connection names it: "pkg/Name", the ROS md5sum of its definition and
// the full definition text (main type, then each dependency after a line of 80 '=' and "MSG: pkg/Name").
struct MessageType {
  std::string name;
  std::string md5sum;
  std::string definition;
};

// One connection (a topic with one type) of a bag; `id` is the bag's connection id.
struct Connection {
  std::uint32_t id = 0;
  std::string topic;
  MessageType type;
  std::string callerid;   // empty when the record has none
  bool latching = false;
};

// One message as read from a bag: its connection (owned by the reader), record time and the
// serialised ROS message bytes.
struct BagMessage {
  const Connection* connection = nullptr;
  Time time;
  std::vector<std::uint8_t> data;

  const std::string& topic() const { return connection->topic; }
  const MessageType& type() const { return connection->type; }
};

// Every failure reading or writing a bag: the text names the file, the byte offset and what was
// expected ("bag.bag: offset 4117: record header length 9999 exceeds the 12 bytes left in the file").
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mwf::rosbag
