#include "hw/rosbag/chunk_codec.hpp"

#include <bzlib.h>

#include <limits>

#include "hw/rosbag/bag_types.hpp"

namespace mwf::rosbag::internal {

std::vector<std::uint8_t> DecompressChunk(const std::string& compression, std::span<const std::uint8_t> data,
                                          std::uint32_t size, const std::string& context) {
  if (size > kMaxChunkSize) {
    throw BagError(context + ": chunk size " + std::to_string(size) + " exceeds the " +
                   std::to_string(kMaxChunkSize) + "-byte limit");
  }
  if (compression == "none") {
    if (data.size() != size) {
      throw BagError(context + ": uncompressed chunk of " + std::to_string(data.size()) +
                     " bytes, its header says size=" + std::to_string(size));
    }
    return {data.begin(), data.end()};
  }
  if (compression == "bz2") {
    std::vector<std::uint8_t> out(size);
    unsigned int out_len = size;
    if (data.size() > std::numeric_limits<unsigned int>::max()) throw BagError(context + ": bz2 chunk too large");
    // bzlib's API takes non-const buffers; it does not write to the source.
    const int rc = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &out_len,
                                              const_cast<char*>(reinterpret_cast<const char*>(data.data())),
                                              static_cast<unsigned int>(data.size()), 0, 0);
    if (rc == BZ_OUTBUFF_FULL) {
      throw BagError(context + ": bz2 chunk decompresses to more than its header's size=" + std::to_string(size));
    }
    if (rc != BZ_OK) {
      throw BagError(context + ": corrupt bz2 chunk data (bzlib error " + std::to_string(rc) + ")");
    }
    if (out_len != size) {
      throw BagError(context + ": bz2 chunk decompressed to " + std::to_string(out_len) +
                     " bytes, its header says size=" + std::to_string(size));
    }
    return out;
  }
  if (compression == "lz4") {
    throw BagError(context + ": lz4 chunks not supported (re-compress the bag with `rosbag compress --bz2` "
                             "or `rosbag decompress`)");
  }
  throw BagError(context + ": unknown chunk compression '" + compression + "' (expected none, bz2 or lz4)");
}

}  // namespace mwf::rosbag::internal
