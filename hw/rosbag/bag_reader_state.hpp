// Internal: the open bag behind BagReader — the record walk that checks every length against the
// bytes left and builds the message index (http://wiki.ros.org/Bags/Format/2.0).
#pragma once

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "hw/rosbag/bag_types.hpp"
#include "hw/rosbag/chunk_codec.hpp"
#include "hw/rosbag/record_io.hpp"

namespace mwf::rosbag {

using internal::Fields;
using internal::Load;

namespace internal {

struct ChunkRef {
  std::uint64_t data_pos = 0;  // file offset of the chunk's (compressed) data
  std::uint32_t data_len = 0;
  std::uint32_t size = 0;      // uncompressed size
  std::string compression;
};

struct Entry {
  Time time;
  std::size_t conn = 0;        // index into connections
  std::size_t chunk = 0;
  std::uint32_t offset = 0;    // of the message bytes in the uncompressed chunk
  std::uint32_t length = 0;
  std::size_t order = 0;       // file order
};

// A record parsed from memory.
struct Record {
  Fields header;
  std::span<const std::uint8_t> data;
  std::size_t next = 0;
};

}  // namespace internal

struct BagReaderState {
  using ChunkRef = internal::ChunkRef;
  using Entry = internal::Entry;
  using Record = internal::Record;

  std::string path;
  std::FILE* file = nullptr;
  std::uint64_t file_size = 0;
  std::vector<Connection> connections;
  std::map<std::uint32_t, std::size_t> conn_index;  // bag id -> index in connections
  std::vector<ChunkRef> chunks;
  std::vector<Entry> entries;
  std::vector<std::pair<std::uint32_t, Entry>> pending;  // entries whose connection id was not yet seen
  std::size_t cached_chunk = static_cast<std::size_t>(-1);
  std::vector<std::uint8_t> cached_data;

  ~BagReaderState() {
    if (file != nullptr) std::fclose(file);
  }

  [[noreturn]] void Fail(std::uint64_t offset, const std::string& what) const {
    throw BagError(path + ": offset " + std::to_string(offset) + ": " + what);
  }
  std::string Where(std::uint64_t offset) const { return path + ": offset " + std::to_string(offset); }

  void ReadAt(std::uint64_t offset, void* out, std::size_t n, const char* what) const {
    if (offset > file_size || n > file_size - offset) {
      Fail(offset, std::string("expected ") + what + " of " + std::to_string(n) + " bytes, only " +
                       std::to_string(offset > file_size ? 0 : file_size - offset) + " left in the file (truncated?)");
    }
    if (n == 0) return;
    if (fseeko(file, static_cast<off_t>(offset), SEEK_SET) != 0 || std::fread(out, 1, n, file) != n) {
      Fail(offset, std::string("read error on ") + what + ": " + std::strerror(errno));
    }
  }

  template <typename T>
  T Int(const Fields& f, const char* name, std::uint64_t rec) const {
    auto it = f.find(name);
    if (it == f.end()) Fail(rec, std::string("record header lacks the field '") + name + "'");
    if (it->second.size() != sizeof(T)) {
      Fail(rec, std::string("field '") + name + "' should be " + std::to_string(sizeof(T)) + " bytes, is " +
                    std::to_string(it->second.size()));
    }
    return Load<T>(reinterpret_cast<const std::uint8_t*>(it->second.data()));
  }
  std::string Str(const Fields& f, const char* name, std::uint64_t rec) const {
    auto it = f.find(name);
    if (it == f.end()) Fail(rec, std::string("record header lacks the field '") + name + "'");
    return it->second;
  }
  Time TimeField(const Fields& f, const char* name, std::uint64_t rec) const {
    const auto v = Int<std::uint64_t>(f, name, rec);
    return Time{static_cast<std::uint32_t>(v & 0xffffffffu), static_cast<std::uint32_t>(v >> 32)};
  }
  std::uint8_t Op(const Fields& f, std::uint64_t rec) const { return Int<std::uint8_t>(f, "op", rec); }

  Fields ParseFields(std::span<const std::uint8_t> block, std::uint64_t block_offset) const {
    std::string err;
    std::size_t at = 0;
    auto f = internal::DecodeFields(block, &err, &at);
    if (!f) Fail(block_offset + at, "expected " + err);
    return *f;
  }

  // Parses the record at `pos` of an in-memory buffer whose byte 0 is at file offset `base` (for
  // messages) — `where` names the buffer in errors.
  Record ParseRecord(std::span<const std::uint8_t> buf, std::size_t pos, std::uint64_t base,
                     const std::string& where) const {
    auto fail = [&](std::size_t at, const std::string& what) {
      throw BagError(Where(base) + " (" + where + " byte " + std::to_string(at) + "): " + what);
    };
    const std::size_t left = buf.size() - pos;
    if (left < 4) fail(pos, "expected a 4-byte record header length, " + std::to_string(left) + " bytes left");
    const auto hlen = Load<std::uint32_t>(buf.data() + pos);
    if (hlen > left - 4) {
      fail(pos, "record header length " + std::to_string(hlen) + " exceeds the " + std::to_string(left - 4) +
                    " bytes left");
    }
    Record r;
    std::string err;
    std::size_t at = 0;
    auto f = internal::DecodeFields(buf.subspan(pos + 4, hlen), &err, &at);
    if (!f) fail(pos + 4 + at, "expected " + err);
    r.header = std::move(*f);
    const std::size_t dpos = pos + 4 + hlen;
    if (buf.size() - dpos < 4) fail(dpos, "expected a 4-byte record data length");
    const auto dlen = Load<std::uint32_t>(buf.data() + dpos);
    if (dlen > buf.size() - dpos - 4) {
      fail(dpos, "record data length " + std::to_string(dlen) + " exceeds the " +
                     std::to_string(buf.size() - dpos - 4) + " bytes left");
    }
    r.data = buf.subspan(dpos + 4, dlen);
    r.next = dpos + 4 + dlen;
    return r;
  }

  void AddConnection(const Fields& header, std::span<const std::uint8_t> data, std::uint64_t rec) {
    const auto id = Int<std::uint32_t>(header, "conn", rec);
    if (conn_index.count(id) != 0) return;  // repeated in the index section
    const Fields d = ParseFields(data, rec);
    Connection c;
    c.id = id;
    c.topic = Str(header, "topic", rec);
    c.type.name = Str(d, "type", rec);
    c.type.md5sum = Str(d, "md5sum", rec);
    auto def = d.find("message_definition");
    if (def != d.end()) c.type.definition = def->second;
    auto caller = d.find("callerid");
    if (caller != d.end()) c.callerid = caller->second;
    auto latch = d.find("latching");
    c.latching = latch != d.end() && latch->second == "1";
    conn_index.emplace(id, connections.size());
    connections.push_back(std::move(c));
  }

  // Parses the connection and message data records of chunk `index` (already decompressed).
  void IndexChunk(std::size_t index, std::span<const std::uint8_t> data, std::uint64_t rec) {
    std::size_t pos = 0;
    while (pos < data.size()) {
      const std::string where = "chunk data";
      Record r = ParseRecord(data, pos, rec, where);
      const std::uint8_t op = Op(r.header, rec);
      if (op == internal::kOpConnection) {
        AddConnection(r.header, r.data, rec);
      } else if (op == internal::kOpMessageData) {
        Entry e;
        e.time = TimeField(r.header, "time", rec);
        e.chunk = index;
        e.offset = static_cast<std::uint32_t>(r.data.data() - data.data());
        e.length = static_cast<std::uint32_t>(r.data.size());
        e.order = entries.size() + pending.size();
        pending.emplace_back(Int<std::uint32_t>(r.header, "conn", rec), e);
      } else {
        Fail(rec, "chunk byte " + std::to_string(pos) + ": unexpected record op " + std::to_string(op) +
                      " inside a chunk (expected connection 0x07 or message data 0x02)");
      }
      pos = r.next;
    }
  }

  void Scan() {
    char magic[internal::kMagicSize];
    ReadAt(0, magic, sizeof(magic), "the '#ROSBAG V2.0' magic line");
    if (std::memcmp(magic, internal::kMagic, sizeof(magic)) != 0) {
      if (std::memcmp(magic, "#ROSBAG V", 9) == 0) Fail(0, "unsupported bag version (only 2.0 is read)");
      Fail(0, "not a ROS bag: expected the '#ROSBAG V2.0' magic line");
    }
    std::uint64_t pos = internal::kMagicSize;
    bool have_header = false;
    std::uint64_t index_pos = 0;
    std::uint32_t chunk_count = 0, conn_count = 0;
    std::size_t chunk_infos = 0;
    while (pos < file_size) {
      const std::uint64_t rec = pos;
      std::uint32_t hlen = 0, dlen = 0;
      ReadAt(pos, &hlen, 4, "a record header length");
      if (hlen > file_size - pos - 4) {
        Fail(rec, "record header length " + std::to_string(hlen) + " exceeds the " +
                      std::to_string(file_size - pos - 4) + " bytes left in the file");
      }
      std::vector<std::uint8_t> hbytes(hlen);
      ReadAt(pos + 4, hbytes.data(), hlen, "a record header");
      const Fields header = ParseFields(hbytes, pos + 4);
      const std::uint64_t dpos = pos + 4 + hlen;
      ReadAt(dpos, &dlen, 4, "a record data length");
      if (dlen > file_size - dpos - 4) {
        Fail(dpos, "record data length " + std::to_string(dlen) + " exceeds the " +
                       std::to_string(file_size - dpos - 4) + " bytes left in the file (truncated?)");
      }
      const std::uint8_t op = Op(header, rec);
      if (!have_header && op != internal::kOpBagHeader) Fail(rec, "expected the bag header record (op 0x03) first");
      switch (op) {
        case internal::kOpBagHeader:
          if (have_header) Fail(rec, "a second bag header record");
          have_header = true;
          index_pos = Int<std::uint64_t>(header, "index_pos", rec);
          conn_count = Int<std::uint32_t>(header, "conn_count", rec);
          chunk_count = Int<std::uint32_t>(header, "chunk_count", rec);
          if (index_pos != 0 && (index_pos > file_size || (index_pos == file_size && conn_count + chunk_count > 0))) {
            Fail(rec, "bag header puts the index at byte " + std::to_string(index_pos) + " but the file has " +
                          std::to_string(file_size) + " bytes (truncated?)");
          }
          break;
        case internal::kOpChunk: {
          ChunkRef c;
          c.compression = Str(header, "compression", rec);
          c.size = Int<std::uint32_t>(header, "size", rec);
          c.data_pos = dpos + 4;
          c.data_len = dlen;
          chunks.push_back(c);
          const std::vector<std::uint8_t> data = LoadChunk(chunks.size() - 1, rec);
          IndexChunk(chunks.size() - 1, data, rec);
          break;
        }
        case internal::kOpConnection: {
          std::vector<std::uint8_t> data(dlen);
          ReadAt(dpos + 4, data.data(), dlen, "connection record data");
          AddConnection(header, data, rec);
          break;
        }
        case internal::kOpChunkInfo:
          ++chunk_infos;
          break;  // the index is rebuilt from the chunks themselves; chunk infos are only counted
        case internal::kOpIndexData:
          break;
        default:
          Fail(rec, "unknown record op " + std::to_string(op) + " (expected 0x02..0x07)");
      }
      pos = dpos + 4 + dlen;
    }
    if (!have_header) Fail(pos, "expected the bag header record after the magic line");
    if (index_pos != 0 && chunks.size() != chunk_count) {
      Fail(internal::kMagicSize, "bag header announces " + std::to_string(chunk_count) + " chunks, the file holds " +
                                     std::to_string(chunks.size()));
    }
    if (index_pos != 0 && chunk_infos != chunk_count) {
      Fail(file_size, "expected " + std::to_string(chunk_count) + " chunk info records at the end of the file, found " +
                          std::to_string(chunk_infos) + " (truncated?)");
    }
    if (index_pos != 0 && connections.size() != conn_count) {
      Fail(internal::kMagicSize, "bag header announces " + std::to_string(conn_count) +
                                     " connections, the file holds " + std::to_string(connections.size()));
    }
    for (auto& [id, e] : pending) {
      auto it = conn_index.find(id);
      if (it == conn_index.end()) Fail(0, "message data refers to connection " + std::to_string(id) + ", which has no record");
      e.conn = it->second;
      entries.push_back(e);
    }
    pending.clear();
    // Connections in id order; entries refer to them by index, so remap.
    std::vector<std::size_t> order(connections.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return connections[a].id < connections[b].id; });
    std::vector<std::size_t> new_index(connections.size());
    std::vector<Connection> sorted;
    for (std::size_t i = 0; i < order.size(); ++i) {
      new_index[order[i]] = i;
      sorted.push_back(std::move(connections[order[i]]));
    }
    connections = std::move(sorted);
    for (Entry& e : entries) e.conn = new_index[e.conn];
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  }

  // The uncompressed data of chunk i (record at file offset rec, for errors).
  std::vector<std::uint8_t> LoadChunk(std::size_t i, std::uint64_t rec) const {
    const ChunkRef& c = chunks[i];
    std::vector<std::uint8_t> raw(c.data_len);
    ReadAt(c.data_pos, raw.data(), raw.size(), "chunk data");
    if (c.compression == "none") {
      if (raw.size() != c.size) {
        Fail(rec, "uncompressed chunk of " + std::to_string(raw.size()) + " bytes, its header says size=" +
                      std::to_string(c.size));
      }
      return raw;
    }
    return internal::DecompressChunk(c.compression, raw, c.size, Where(rec));
  }

  const std::vector<std::uint8_t>& Chunk(std::size_t i) {
    if (cached_chunk != i) {
      cached_chunk = static_cast<std::size_t>(-1);
      cached_data = LoadChunk(i, chunks[i].data_pos);
      cached_chunk = i;
    }
    return cached_data;
  }
};

}  // namespace mwf::rosbag
