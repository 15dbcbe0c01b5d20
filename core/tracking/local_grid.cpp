// Local static-object grid for the free-space test of person initiation (paper II-A).
#include "core/tracking/local_grid.hpp"

#include <cmath>

namespace mwf::tracking {

bool LocalGrid::Key(const Eigen::Vector2d& p, std::uint64_t& key) const {
  if (!p.allFinite()) return false;
  const double fx = std::floor(p.x() / config_.resolution_m);
  const double fy = std::floor(p.y() / config_.resolution_m);
  constexpr double kLimit = 1e9;  // ±1e8 m at 0.1 m cells: beyond that a point is not a local one
  if (std::abs(fx) > kLimit || std::abs(fy) > kLimit) return false;
  const auto ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(fx));
  const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(fy));
  key = (static_cast<std::uint64_t>(ix) << 32) | iy;
  return true;
}

double LocalGrid::Decayed(const Cell& c, double stamp_s) const {
  const double age = stamp_s - c.stamp_s;
  if (age <= 0.0) return c.evidence_s;
  return c.evidence_s * std::exp(-age / config_.decay_time_s);
}

void LocalGrid::Insert(const std::vector<Eigen::Vector2d>& points_in_odom, double stamp_s, double dt_s) {
  std::uint64_t previous = 0;
  bool has_previous = false;
  for (const Eigen::Vector2d& p : points_in_odom) {
    std::uint64_t key = 0;
    if (!Key(p, key)) continue;
    if (has_previous && key == previous) continue;  // neighbouring beams often share a cell
    previous = key;
    has_previous = true;
    Cell& c = cells_[key];
    if (c.evidence_s > 0.0 && c.stamp_s == stamp_s) continue;  // already credited this scan
    c.evidence_s = Decayed(c, stamp_s) + dt_s;
    c.stamp_s = stamp_s;
  }
}

bool LocalGrid::IsFree(const Eigen::Vector2d& p_in_odom, double stamp_s) const {
  std::uint64_t key = 0;
  if (!Key(p_in_odom, key)) return false;
  const auto it = cells_.find(key);
  if (it == cells_.end()) return true;
  return Decayed(it->second, stamp_s) < config_.occupied_time_s;
}

void LocalGrid::Prune(const Eigen::Vector2d& sensor_in_odom, double stamp_s) {
  const double r2 = config_.radius_m * config_.radius_m;
  const double negligible = 0.05 * config_.occupied_time_s;
  for (auto it = cells_.begin(); it != cells_.end();) {
    const auto ix = static_cast<std::int32_t>(static_cast<std::uint32_t>(it->first >> 32));
    const auto iy = static_cast<std::int32_t>(static_cast<std::uint32_t>(it->first & 0xffffffffu));
    const Eigen::Vector2d centre((ix + 0.5) * config_.resolution_m, (iy + 0.5) * config_.resolution_m);
    if ((centre - sensor_in_odom).squaredNorm() > r2 || Decayed(it->second, stamp_s) < negligible)
      it = cells_.erase(it);
    else
      ++it;
  }
}

}  // namespace mwf::tracking
