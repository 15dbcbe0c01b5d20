// Internal: bag 2.0 record headers ("name=value" fields, each behind a 4-byte little-endian length)
// and little-endian integer packing shared by the reader and the writer.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hw/rosbag/bag_types.hpp"

namespace mwf::rosbag::internal {

static_assert(std::endian::native == std::endian::little, "bag codec assumes a little-endian host");

inline constexpr char kMagic[] = "#ROSBAG V2.0\n";
inline constexpr std::size_t kMagicSize = 13;
inline constexpr std::size_t kBagHeaderRecordSize = 4096;  // rosbag pads header + data of the bag header to this

enum Op : std::uint8_t {
  kOpMessageData = 0x02,
  kOpBagHeader = 0x03,
  kOpIndexData = 0x04,
  kOpChunk = 0x05,
  kOpChunkInfo = 0x06,
  kOpConnection = 0x07,
};

// Record header fields by name (values are raw bytes).
using Fields = std::map<std::string, std::string>;

// Packs a little-endian integer as a field value.
template <typename T>
std::string Pack(T v) {
  std::string s(sizeof(T), '\0');
  std::memcpy(s.data(), &v, sizeof(T));
  return s;
}
inline std::string PackTime(Time t) { return Pack(t.sec) + Pack(t.nsec); }

// Appends a little-endian integer to a byte buffer.
template <typename T>
void Append(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.insert(out.end(), b, b + sizeof(T));
}

// Serialises fields as a header block: per field uint32 length then "name=value" (no total length).
std::vector<std::uint8_t> EncodeFields(const Fields& fields);
// Appends one record: uint32 header length, header, uint32 data length, data.
void AppendRecord(std::vector<std::uint8_t>& out, const Fields& header, std::span<const std::uint8_t> data);

// Parses a header block; on error returns nullopt and sets *error to what was expected, with the
// offset inside the block in *error_offset.
std::optional<Fields> DecodeFields(std::span<const std::uint8_t> block, std::string* error,
                                   std::size_t* error_offset);

// Reads little-endian integer T from `bytes` at `at` (caller checked the size).
template <typename T>
T Load(const std::uint8_t* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return v;
}

}  // namespace mwf::rosbag::internal
