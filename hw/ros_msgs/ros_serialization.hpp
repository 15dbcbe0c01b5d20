// ROS 1 message serialisation primitives: little-endian fixed-size fields, strings and arrays with a
// uint32 length prefix (http://wiki.ros.org/msg, "Serialization"). Decoding is bounds-checked.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hw/rosbag/bag_types.hpp"

namespace mwf::ros_msgs {

using Bytes = std::vector<std::uint8_t>;
using rosbag::Time;

// A message that does not decode: the text names the message type, the field and the byte offset.
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Appends fields in ROS wire format.
class RosWriter {
 public:
  // Appends a fixed-size arithmetic value, little-endian.
  template <typename T>
  void Put(T v) {
    static_assert(std::is_arithmetic_v<T>);
    const std::size_t n = bytes_.size();
    bytes_.resize(n + sizeof(T));
    std::memcpy(bytes_.data() + n, &v, sizeof(T));
  }
  // Appends a uint32 length and the characters.
  void PutString(const std::string& s);
  // Appends sec and nsec.
  void PutTime(Time t) { Put(t.sec); Put(t.nsec); }
  // Appends a uint32 element count (throws std::length_error above 2^32-1).
  void PutLength(std::size_t n);
  const Bytes& bytes() const { return bytes_; }
  Bytes Take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

// Reads fields in ROS wire format from a byte span; every read checks the bytes left.
class RosReader {
 public:
  // `what` names the message type in errors ("sensor_msgs/LaserScan").
  RosReader(std::span<const std::uint8_t> data, std::string what) : data_(data), what_(std::move(what)) {}

  // Reads a fixed-size arithmetic value; `field` names it in errors.
  template <typename T>
  T Get(const char* field) {
    static_assert(std::is_arithmetic_v<T>);
    Need(sizeof(T), field);
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // Reads a length-prefixed string.
  std::string GetString(const char* field);
  Time GetTime(const char* field);
  // Reads an array length and checks that `n * min_element_bytes` fit in what is left.
  std::size_t GetLength(const char* field, std::size_t min_element_bytes);
  // Throws unless every byte was consumed.
  void ExpectEnd() const;
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  void Need(std::size_t n, const char* field) const;
  std::span<const std::uint8_t> data_;
  std::string what_;
  std::size_t pos_ = 0;
};

}  // namespace mwf::ros_msgs
