#include "hw/rosbag/chunk_codec.hpp"

#include <bzlib.h>
#ifdef MWF_HAVE_LZ4
#include <lz4frame.h>
#endif

#include <limits>

#include "hw/rosbag/bag_types.hpp"

namespace mwf::rosbag::internal {

#ifdef MWF_HAVE_LZ4
namespace {

// roslz4 chunks are LZ4 frames (magic 0x184D2204); decodes exactly `size` bytes.
std::vector<std::uint8_t> DecompressLz4(std::span<const std::uint8_t> data, std::uint32_t size,
                                        const std::string& context) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
    throw BagError(context + ": cannot create an lz4 decompression context");
  }
  std::vector<std::uint8_t> out(size);
  std::size_t in_pos = 0, out_pos = 0, hint = 1;
  while (hint != 0 && in_pos < data.size()) {
    std::size_t in_len = data.size() - in_pos, out_len = out.size() - out_pos;
    hint = LZ4F_decompress(ctx, out.data() + out_pos, &out_len, data.data() + in_pos, &in_len, nullptr);
    if (LZ4F_isError(hint)) {
      const std::string err = LZ4F_getErrorName(hint);
      LZ4F_freeDecompressionContext(ctx);
      throw BagError(context + ": corrupt lz4 chunk data (" + err + ")");
    }
    in_pos += in_len;
    out_pos += out_len;
    if (in_len == 0 && out_len == 0) break;  // no progress: output full or input exhausted
  }
  LZ4F_freeDecompressionContext(ctx);
  if (hint != 0 || out_pos != size) {
    throw BagError(context + ": lz4 chunk decoded to " + std::to_string(out_pos) + " bytes" +
                   (hint != 0 ? " with an unfinished frame" : "") + ", its header says size=" + std::to_string(size));
  }
  return out;
}

}  // namespace
#endif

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
#ifdef MWF_HAVE_LZ4
    return DecompressLz4(data, size, context);
#else
    throw BagError(context + ": lz4 chunks not supported (re-compress the bag with `rosbag compress --bz2` "
                             "or `rosbag decompress`)");
#endif
  }
  throw BagError(context + ": unknown chunk compression '" + compression + "' (expected none, bz2 or lz4)");
}

}  // namespace mwf::rosbag::internal
