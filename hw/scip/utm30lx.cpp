#include "hw/scip/utm30lx.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::scip {

LaserScan ScanFromScip(const ScanData& data, const MeasureCommand& cmd, double stamp_s, const SensorSpec& spec) {
  const int cluster = std::max(1, cmd.cluster);
  LaserScan s;
  s.stamp_s = stamp_s;
  s.angle_min = spec.StepAngle(cmd.start_step + 0.5 * (cluster - 1));
  s.angle_increment = cluster * 2.0 * M_PI / spec.ares;
  s.angle_max = s.angle_min + static_cast<double>(data.ranges_mm.empty() ? 0 : data.ranges_mm.size() - 1) * s.angle_increment;
  s.scan_time_s = 60.0 / spec.scan_rpm;
  s.time_increment_s = s.scan_time_s / spec.ares;
  s.range_min = spec.dmin_mm / 1000.0;
  s.range_max = spec.dmax_mm / 1000.0;
  for (std::uint32_t mm : data.ranges_mm) s.ranges.push_back(static_cast<float>(mm / 1000.0));
  if (data.intensities.size() == data.ranges_mm.size()) {
    for (std::uint32_t v : data.intensities) s.intensities.push_back(static_cast<float>(v));
  }
  return s;
}

ScanData ScipFromScan(const LaserScan& scan, const MeasureCommand& cmd, std::uint32_t timestamp_ms,
                      const SensorSpec& spec) {
  const int cluster = std::max(1, cmd.cluster);
  ScanData d;
  d.timestamp_ms = timestamp_ms & 0xffffffu;
  for (int first = cmd.start_step; first <= cmd.end_step; first += cluster) {
    std::uint32_t best = 0;
    std::uint32_t best_intensity = 0;
    bool any = false;
    for (int step = first; step < first + cluster && step <= cmd.end_step; ++step) {
      std::uint32_t mm = 1;
      std::uint32_t intensity = 0;
      if (scan.angle_increment != 0.0 && !scan.ranges.empty()) {
        const double i = std::round((spec.StepAngle(step) - scan.angle_min) / scan.angle_increment);
        if (i >= 0 && i < static_cast<double>(scan.size()) && scan.IsValid(static_cast<std::size_t>(i))) {
          const double r = std::round(scan.ranges[static_cast<std::size_t>(i)] * 1000.0);
          mm = static_cast<std::uint32_t>(std::clamp(r, static_cast<double>(spec.dmin_mm), static_cast<double>(spec.dmax_mm)));
          const auto bi = static_cast<std::size_t>(i);
          // The scan's own intensity when it has one, else a return falling off with range.
          const double v = bi < scan.intensities.size() ? static_cast<double>(scan.intensities[bi])
                                                        : 4.0e6 / std::max(100.0, r);
          intensity = static_cast<std::uint32_t>(std::clamp(std::round(v), 0.0, 262143.0));
        }
      }
      // Minimum over the cluster, error codes only when no step has a distance.
      if (!any || (mm >= 20 && (best < 20 || mm < best))) {
        best = mm;
        best_intensity = intensity;
      }
      any = true;
    }
    d.ranges_mm.push_back(best);
    if (cmd.intensity) d.intensities.push_back(best_intensity);
  }
  return d;
}

}  // namespace mwf::scip
