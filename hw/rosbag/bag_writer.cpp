// Bag 2.0 writer (http://wiki.ros.org/Bags/Format/2.0): magic, a 4096-byte bag header record patched
// at Close(), chunks of connection + message data records each followed by its index data records,
// then the connection records and one chunk info record per chunk.
#include "hw/rosbag/bag_writer.hpp"

#include <bzlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "hw/rosbag/record_io.hpp"

namespace mwf::rosbag {

using internal::Append;
using internal::AppendRecord;
using internal::Fields;
using internal::Pack;
using internal::PackTime;

namespace {

std::vector<std::uint8_t> ConnectionRecord(const Connection& c) {
  Fields data{{"topic", c.topic}, {"type", c.type.name}, {"md5sum", c.type.md5sum},
              {"message_definition", c.type.definition}};
  if (!c.callerid.empty()) data["callerid"] = c.callerid;
  if (c.latching) data.emplace("latching", std::string(1, '1'));
  const std::vector<std::uint8_t> body = internal::EncodeFields(data);
  std::vector<std::uint8_t> out;
  AppendRecord(out, {{"op", Pack(internal::kOpConnection)}, {"conn", Pack(c.id)}, {"topic", c.topic}}, body);
  return out;
}

std::vector<std::uint8_t> BagHeaderRecord(std::uint64_t index_pos, std::uint32_t conn_count,
                                          std::uint32_t chunk_count) {
  const Fields h{{"op", Pack(internal::kOpBagHeader)}, {"index_pos", Pack(index_pos)},
                 {"conn_count", Pack(conn_count)}, {"chunk_count", Pack(chunk_count)}};
  const std::size_t header_size = internal::EncodeFields(h).size();
  const std::vector<std::uint8_t> padding(internal::kBagHeaderRecordSize - header_size, ' ');
  std::vector<std::uint8_t> out;
  AppendRecord(out, h, padding);
  return out;
}

}  // namespace

BagWriter::BagWriter(const std::string& path, BagWriterOptions options) : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw BagError(path + ": cannot create bag: " + std::strerror(errno));
  Put(std::vector<std::uint8_t>(internal::kMagic, internal::kMagic + internal::kMagicSize));
  Put(BagHeaderRecord(0, 0, 0));
}

BagWriter::~BagWriter() {
  try {
    Close();
  } catch (const std::exception&) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
  }
}

void BagWriter::Put(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw BagError(path_ + ": write failed at offset " + std::to_string(position_) + ": " + std::strerror(errno));
  }
  position_ += bytes.size();
}

void BagWriter::Write(const std::string& topic, const MessageType& type, Time time,
                      std::span<const std::uint8_t> data) {
  WriteImpl(topic, type, time, data, false, "");
}

void BagWriter::WriteLatched(const std::string& topic, const MessageType& type, Time time,
                             std::span<const std::uint8_t> data, const std::string& callerid) {
  WriteImpl(topic, type, time, data, true, callerid);
}

void BagWriter::WriteImpl(const std::string& topic, const MessageType& type, Time time,
                          std::span<const std::uint8_t> data, bool latching, const std::string& callerid) {
  if (file_ == nullptr) throw BagError(path_ + ": write after Close()");
  if (time.nsec >= 1000000000u) throw BagError(path_ + ": message time nsec must be < 1e9 on topic " + topic);
  auto it = topic_ids_.find(topic);
  std::uint32_t id = 0;
  if (it == topic_ids_.end()) {
    if (topic.empty() || type.name.empty() || type.md5sum.empty()) {
      throw BagError(path_ + ": a connection needs a topic, a type name and an md5sum");
    }
    id = static_cast<std::uint32_t>(connections_.size());
    Connection c{id, topic, type, callerid, latching};
    connections_.push_back(c);
    topic_ids_.emplace(topic, id);
    const std::vector<std::uint8_t> rec = ConnectionRecord(c);
    chunk_.insert(chunk_.end(), rec.begin(), rec.end());
  } else {
    id = it->second;
    const Connection& c = connections_[id];
    if (c.type.name != type.name || c.type.md5sum != type.md5sum) {
      throw BagError(path_ + ": topic " + topic + " holds " + c.type.name + " [" + c.type.md5sum +
                     "], cannot add " + type.name + " [" + type.md5sum + "]");
    }
  }
  if (chunk_.size() > std::numeric_limits<std::uint32_t>::max() - data.size() - 1024) FlushChunk();
  if (open_chunk_.counts.empty()) {
    open_chunk_.start = time;
    open_chunk_.end = time;
  }
  open_chunk_.start = std::min(open_chunk_.start, time);
  open_chunk_.end = std::max(open_chunk_.end, time);
  ++open_chunk_.counts[id];
  chunk_index_[id].push_back({time, static_cast<std::uint32_t>(chunk_.size())});
  AppendRecord(chunk_, {{"op", Pack(internal::kOpMessageData)}, {"conn", Pack(id)}, {"time", PackTime(time)}},
               data);
  ++message_count_;
  if (chunk_.size() >= options_.chunk_threshold_bytes) FlushChunk();
}

void BagWriter::FlushChunk() {
  if (open_chunk_.counts.empty()) {
    // Only connection records (cannot happen: a connection is created with its first message).
    return;
  }
  open_chunk_.position = position_;
  std::vector<std::uint8_t> rec;
  const auto size = static_cast<std::uint32_t>(chunk_.size());
  if (options_.bz2) {
    std::vector<char> packed(chunk_.size() + chunk_.size() / 100 + 600);
    auto packed_len = static_cast<unsigned int>(packed.size());
    const int rc = BZ2_bzBuffToBuffCompress(packed.data(), &packed_len, reinterpret_cast<char*>(chunk_.data()),
                                            size, 9, 0, 30);
    if (rc != BZ_OK) throw BagError(path_ + ": bz2 compression failed (code " + std::to_string(rc) + ")");
    const auto* p = reinterpret_cast<const std::uint8_t*>(packed.data());
    AppendRecord(rec, {{"op", Pack(internal::kOpChunk)}, {"compression", "bz2"}, {"size", Pack(size)}},
                 std::span<const std::uint8_t>(p, packed_len));
  } else {
    AppendRecord(rec, {{"op", Pack(internal::kOpChunk)}, {"compression", "none"}, {"size", Pack(size)}}, chunk_);
  }
  for (auto& [id, entries] : chunk_index_) {
    // Index entries sorted by time (as rosbag writes them; readers merge per-connection indexes).
    std::stable_sort(entries.begin(), entries.end(),
                     [](const IndexEntry& a, const IndexEntry& b) { return a.time < b.time; });
    std::vector<std::uint8_t> data;
    for (const IndexEntry& e : entries) {
      Append(data, e.time.sec);
      Append(data, e.time.nsec);
      Append(data, e.offset);
    }
    AppendRecord(rec, {{"op", Pack(internal::kOpIndexData)}, {"ver", Pack(std::uint32_t{1})}, {"conn", Pack(id)},
                       {"count", Pack(static_cast<std::uint32_t>(entries.size()))}},
                 data);
  }
  Put(rec);
  chunks_.push_back(open_chunk_);
  open_chunk_ = ChunkInfo{};
  chunk_.clear();
  chunk_index_.clear();
}

void BagWriter::Close() {
  if (file_ == nullptr) return;
  FlushChunk();
  const std::uint64_t index_pos = position_;
  std::vector<std::uint8_t> tail;
  for (const Connection& c : connections_) {
    const std::vector<std::uint8_t> r = ConnectionRecord(c);
    tail.insert(tail.end(), r.begin(), r.end());
  }
  for (const ChunkInfo& ch : chunks_) {
    std::vector<std::uint8_t> data;
    for (const auto& [id, count] : ch.counts) {
      Append(data, id);
      Append(data, count);
    }
    AppendRecord(tail, {{"op", Pack(internal::kOpChunkInfo)}, {"ver", Pack(std::uint32_t{1})},
                        {"chunk_pos", Pack(ch.position)}, {"start_time", PackTime(ch.start)},
                        {"end_time", PackTime(ch.end)}, {"count", Pack(static_cast<std::uint32_t>(ch.counts.size()))}},
                 data);
  }
  Put(tail);
  const std::vector<std::uint8_t> header = BagHeaderRecord(
      index_pos, static_cast<std::uint32_t>(connections_.size()), static_cast<std::uint32_t>(chunks_.size()));
  std::FILE* f = file_;
  file_ = nullptr;
  const bool ok = std::fseek(f, static_cast<long>(internal::kMagicSize), SEEK_SET) == 0 &&
                  std::fwrite(header.data(), 1, header.size(), f) == header.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw BagError(path_ + ": failed to finish the bag: " + std::strerror(errno));
}

}  // namespace mwf::rosbag
