// Odometry-corrected local occupancy grid of static (non-leg) clusters that decides "free space"
// for person initiation (paper Section II-A; Leigh et al. 2015 keep such a grid for the same test).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mwf::tracking {

// Evidence of a cell is the time (s) during which non-leg points were seen in it, decaying with
// time constant decay_time_s; a cell is occupied when its evidence reaches occupied_time_s. Using
// seconds rather than hit counts makes the test the same at 40 Hz and at 10 Hz.
struct LocalGridConfig {
  double resolution_m = 0.1;
  double decay_time_s = 3.0;
  double occupied_time_s = 0.2;
  double radius_m = 15.0;  // cells farther than this from the sensor are forgotten
  bool operator==(const LocalGridConfig&) const = default;
};

// Sparse grid in the odometry frame; only cells that ever held a point are stored.
class LocalGrid {
 public:
  explicit LocalGrid(const LocalGridConfig& config = {}) : config_(config) {}

  // Adds the non-leg points of one scan (odometry frame) seen at stamp_s, each cell at most once
  // per scan, crediting it with dt_s (the scan period) of evidence. Non-finite points are ignored.
  void Insert(const std::vector<Eigen::Vector2d>& points_in_odom, double stamp_s, double dt_s);
  // True unless the cell holding p (odometry frame) is occupied at stamp_s.
  bool IsFree(const Eigen::Vector2d& p_in_odom, double stamp_s) const;
  // Drops cells far from sensor_in_odom or with negligible evidence.
  void Prune(const Eigen::Vector2d& sensor_in_odom, double stamp_s);
  void Clear() { cells_.clear(); }
  std::size_t size() const { return cells_.size(); }

 private:
  struct Cell {
    double evidence_s = 0.0;
    double stamp_s = 0.0;  // time the evidence refers to
  };
  bool Key(const Eigen::Vector2d& p, std::uint64_t& key) const;
  double Decayed(const Cell& c, double stamp_s) const;

  LocalGridConfig config_;
  std::unordered_map<std::uint64_t, Cell> cells_;
};

}  // namespace mwf::tracking
