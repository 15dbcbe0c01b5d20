#include "hw/rosbag/record_io.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mwf::rosbag {

Time Time::FromSec(double s) {
  if (!std::isfinite(s) || s < 0.0 || s >= 4294967296.0) {
    throw std::invalid_argument("ROS time must be finite and in [0, 2^32) s, got " + std::to_string(s));
  }
  double whole = std::floor(s);
  auto nsec = static_cast<std::int64_t>(std::llround((s - whole) * 1e9));
  if (nsec >= 1000000000) {
    nsec -= 1000000000;
    whole += 1.0;
  }
  if (whole >= 4294967296.0) {
    throw std::invalid_argument("ROS time overflows 2^32 s: " + std::to_string(s));
  }
  return Time{static_cast<std::uint32_t>(whole), static_cast<std::uint32_t>(nsec)};
}

namespace internal {

std::vector<std::uint8_t> EncodeFields(const Fields& fields) {
  std::vector<std::uint8_t> out;
  for (const auto& [name, value] : fields) {
    const std::size_t n = name.size() + 1 + value.size();
    if (n > std::numeric_limits<std::uint32_t>::max()) throw BagError("bag header field too long: " + name);
    Append(out, static_cast<std::uint32_t>(n));
    out.insert(out.end(), name.begin(), name.end());
    out.push_back('=');
    out.insert(out.end(), value.begin(), value.end());
  }
  return out;
}

void AppendRecord(std::vector<std::uint8_t>& out, const Fields& header, std::span<const std::uint8_t> data) {
  const std::vector<std::uint8_t> h = EncodeFields(header);
  if (data.size() > std::numeric_limits<std::uint32_t>::max()) throw BagError("bag record data over 4 GiB");
  Append(out, static_cast<std::uint32_t>(h.size()));
  out.insert(out.end(), h.begin(), h.end());
  Append(out, static_cast<std::uint32_t>(data.size()));
  out.insert(out.end(), data.begin(), data.end());
}

std::optional<Fields> DecodeFields(std::span<const std::uint8_t> block, std::string* error,
                                   std::size_t* error_offset) {
  Fields fields;
  std::size_t pos = 0;
  while (pos < block.size()) {
    *error_offset = pos;
    if (block.size() - pos < 4) {
      *error = "a 4-byte header field length, found " + std::to_string(block.size() - pos) + " bytes";
      return std::nullopt;
    }
    const auto len = Load<std::uint32_t>(block.data() + pos);
    pos += 4;
    if (len > block.size() - pos) {
      *error = "a header field of " + std::to_string(len) + " bytes within the " +
               std::to_string(block.size() - pos) + " bytes left of the record header";
      return std::nullopt;
    }
    const auto* f = reinterpret_cast<const char*>(block.data() + pos);
    std::size_t eq = 0;
    while (eq < len && f[eq] != '=') ++eq;
    if (eq == len || eq == 0) {
      *error = "a header field of the form name=value";
      return std::nullopt;
    }
    std::string name(f, eq);
    if (fields.count(name) != 0) {
      *error = "header field '" + name + "' only once";
      return std::nullopt;
    }
    fields.emplace(std::move(name), std::string(f + eq + 1, len - eq - 1));
    pos += len;
  }
  return fields;
}

}  // namespace internal
}  // namespace mwf::rosbag
