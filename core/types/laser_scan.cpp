#include "core/types/laser_scan.hpp"

#include <sstream>

namespace mwf {

std::optional<std::string> CheckScanConsistency(const LaserScan& s) {
  std::ostringstream e;
  if (s.ranges.empty()) return std::string("scan has no ranges");
  if (!std::isfinite(s.stamp_s)) {
    e << "stamp must be finite, got " << s.stamp_s;
    return e.str();
  }
  if (!std::isfinite(s.angle_increment) || s.angle_increment == 0.0) {
    e << "angle_increment must be finite and non-zero, got " << s.angle_increment;
    return e.str();
  }
  if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_max)) return std::string("angle limits must be finite");
  if (!(s.range_min >= 0.0) || !(s.range_max > s.range_min)) {
    e << "range limits must satisfy 0 <= range_min < range_max, got [" << s.range_min << ", " << s.range_max << "]";
    return e.str();
  }
  const double n_from_angles = (s.angle_max - s.angle_min) / s.angle_increment + 1.0;
  if (std::abs(n_from_angles - static_cast<double>(s.ranges.size())) > 1.5) {
    e << "angle fields give " << n_from_angles << " beams but the scan has " << s.ranges.size() << " ranges";
    return e.str();
  }
  if (!s.intensities.empty() && s.intensities.size() != s.ranges.size()) {
    e << "scan has " << s.intensities.size() << " intensities for " << s.ranges.size() << " ranges";
    return e.str();
  }
  return std::nullopt;
}

}  // namespace mwf
