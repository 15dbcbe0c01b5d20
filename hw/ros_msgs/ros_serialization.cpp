#include "hw/ros_msgs/ros_serialization.hpp"

#include <limits>

namespace mwf::ros_msgs {

void RosWriter::PutString(const std::string& s) {
  PutLength(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void RosWriter::PutLength(std::size_t n) {
  if (n > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("ROS array or string over 2^32 elements");
  Put(static_cast<std::uint32_t>(n));
}

void RosReader::Need(std::size_t n, const char* field) const {
  if (n > data_.size() - pos_) {
    throw DecodeError(what_ + ": field '" + field + "' at byte " + std::to_string(pos_) + " needs " +
                      std::to_string(n) + " bytes, the message has " + std::to_string(data_.size() - pos_) + " left");
  }
}

std::string RosReader::GetString(const char* field) {
  const std::size_t n = GetLength(field, 1);
  std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
  pos_ += n;
  return s;
}

Time RosReader::GetTime(const char* field) {
  Time t;
  t.sec = Get<std::uint32_t>(field);
  t.nsec = Get<std::uint32_t>(field);
  return t;
}

std::size_t RosReader::GetLength(const char* field, std::size_t min_element_bytes) {
  const std::size_t at = pos_;
  const auto n = static_cast<std::size_t>(Get<std::uint32_t>(field));
  if (min_element_bytes > 0 && n > remaining() / min_element_bytes) {
    throw DecodeError(what_ + ": field '" + field + "' at byte " + std::to_string(at) + " claims " +
                      std::to_string(n) + " elements of >= " + std::to_string(min_element_bytes) +
                      " bytes, the message has " + std::to_string(remaining()) + " bytes left");
  }
  return n;
}

void RosReader::ExpectEnd() const {
  if (pos_ != data_.size()) {
    throw DecodeError(what_ + ": " + std::to_string(data_.size() - pos_) + " unexpected bytes after the message end at byte " +
                      std::to_string(pos_) + " (wrong type or md5?)");
  }
}

}  // namespace mwf::ros_msgs
