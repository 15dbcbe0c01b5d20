// Writer of ROS bag format 2.0 files: uncompressed chunks, connection records with topic, type,
// md5sum and full message_definition, per-chunk index data, and the closing connection + chunk-info
// records, so rosbag info / rosbag play / python rosbag read them. No ROS needed.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "hw/rosbag/bag_types.hpp"

namespace mwf::rosbag {

struct BagWriterOptions {
  std::size_t chunk_threshold_bytes = 768 * 1024;  // a chunk is closed once its data exceed this
  bool bz2 = false;                                  // bz2-compress chunks (default: uncompressed)
};

// Writes one bag file. Messages may come in any time order: each chunk records its time range and
// its index entries sorted by time, but readers that merge per-connection indexes (python rosbag)
// replay in time order only if times do not go back across chunks, so write in time order.
// Close() (or the destructor) finishes the file; until then it is not a valid bag.
class BagWriter {
 public:
  // Creates (truncates) `path`; throws BagError when it cannot be opened.
  explicit BagWriter(const std::string& path, BagWriterOptions options = {});
  // Closes the file; errors are swallowed here, so call Close() to see them.
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Appends one serialised message on `topic` recorded at `time`. The first message on a topic
  // creates its connection; a later one with a different type name or md5sum throws BagError.
  void Write(const std::string& topic, const MessageType& type, Time time,
             std::span<const std::uint8_t> data);
  // Like Write, and marks the topic's connection latching with the given callerid (first call wins).
  void WriteLatched(const std::string& topic, const MessageType& type, Time time,
                    std::span<const std::uint8_t> data, const std::string& callerid = "");
  // Flushes the open chunk, writes connection and chunk-info records and patches the bag header.
  // Idempotent; throws BagError on I/O failure.
  void Close();
  // Number of messages written so far.
  std::size_t message_count() const { return message_count_; }

 private:
  struct ChunkInfo {
    std::uint64_t position = 0;
    Time start, end;
    std::map<std::uint32_t, std::uint32_t> counts;  // connection id -> messages in the chunk
  };
  struct IndexEntry {
    Time time;
    std::uint32_t offset = 0;
  };
  void WriteImpl(const std::string& topic, const MessageType& type, Time time,
                 std::span<const std::uint8_t> data, bool latching, const std::string& callerid);
  void FlushChunk();
  void Put(const std::vector<std::uint8_t>& bytes);

  std::string path_;
  BagWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t position_ = 0;
  std::vector<Connection> connections_;
  std::map<std::string, std::uint32_t> topic_ids_;
  std::vector<std::uint8_t> chunk_;  // uncompressed data of the open chunk
  std::map<std::uint32_t, std::vector<IndexEntry>> chunk_index_;
  ChunkInfo open_chunk_;
  std::vector<ChunkInfo> chunks_;
  std::size_t message_count_ = 0;
};

}  // namespace mwf::rosbag
