// Internal: decompression of bag chunk data (none, bz2; lz4 is reported as unsupported).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mwf::rosbag::internal {

// Largest uncompressed chunk accepted (a corrupt size field must not allocate gigabytes).
inline constexpr std::uint32_t kMaxChunkSize = 512u * 1024u * 1024u;

// Returns the `size` uncompressed bytes of a chunk stored with `compression`; throws BagError with
// `context` ("file: offset N") prefixed when the codec is unknown or the data do not decompress to
// exactly `size` bytes.
std::vector<std::uint8_t> DecompressChunk(const std::string& compression, std::span<const std::uint8_t> data,
                                          std::uint32_t size, const std::string& context);

}  // namespace mwf::rosbag::internal
