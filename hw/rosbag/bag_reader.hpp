// Reader of ROS bag format 2.0 files (uncompressed, bz2 and — when built with liblz4 — lz4 chunks;
// otherwise lz4 chunks are reported as unsupported). Our own implementation of http://wiki.ros.org/Bags/Format/2.0; no ROS needed.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hw/rosbag/bag_types.hpp"

namespace mwf::rosbag {

struct BagReaderState;  // the open file and its message index (bag_reader.cpp)

// An open bag. The constructor walks every record of the file once (bounding each length by what is
// left of the file, so a truncated or corrupt file gives a BagError, never a crash or a hang) and
// builds a message index; messages are then read chunk by chunk on demand. Not thread-safe.
class BagReader {
 public:
  // Opens and indexes `path`; throws BagError naming the file, the byte offset and what was expected.
  explicit BagReader(const std::string& path);
  ~BagReader();
  BagReader(BagReader&&) noexcept;
  BagReader& operator=(BagReader&&) noexcept;
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  // The file this reader was opened on.
  const std::string& path() const;
  // Every connection of the bag, in id order.
  const std::vector<Connection>& connections() const;
  // Sorted unique topic names.
  std::vector<std::string> Topics() const;
  // The first connection on `topic`, or nullptr when the bag has none.
  const Connection* FindConnection(const std::string& topic) const;
  // Number of messages on `topic` (all topics when empty).
  std::size_t MessageCount(const std::string& topic = "") const;
  // Earliest and latest record time (zero when the bag has no messages).
  Time StartTime() const;
  Time EndTime() const;

  // Calls fn for each message on `topics` (all when empty) in record-time order, ties in file order.
  // The BagMessage reference is valid only during the call. Throws BagError on corrupt chunks.
  void ForEach(const std::function<void(const BagMessage&)>& fn,
               const std::vector<std::string>& topics = {}) const;
  // All messages on `topics` (all when empty) in record-time order.
  std::vector<BagMessage> ReadAll(const std::vector<std::string>& topics = {}) const;

 private:
  std::unique_ptr<BagReaderState> state_;
};

}  // namespace mwf::rosbag
