// A dense occupancy grid for exchange between modules (SLAM results, ground-truth maps, exports).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types/pose2.hpp"

namespace mwf {

// Cell (ix, iy) covers [origin.x + ix·res, origin.x + (ix+1)·res) × [same in y], row-major with
// iy = 0 the bottom row (the ROS nav_msgs/OccupancyGrid layout, origin.theta = 0). Cell values:
// occupancy probability in [0, 1], or kUnknown (-1) for never observed.
struct OccupancyGrid {
  static constexpr float kUnknown = -1.0f;

  double resolution_m = 0.02;
  Pose2 origin;  // pose of cell (0,0)'s lower-left corner in the map frame
  int width = 0;
  int height = 0;
  std::vector<float> cells;  // width * height

  OccupancyGrid() = default;
  OccupancyGrid(double res, Pose2 o, int w, int h)
      : resolution_m(res), origin(o), width(w), height(h), cells(static_cast<std::size_t>(w) * h, kUnknown) {}

  float& at(int ix, int iy) { return cells[static_cast<std::size_t>(iy) * width + ix]; }
  float at(int ix, int iy) const { return cells[static_cast<std::size_t>(iy) * width + ix]; }
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  // Cell holding a map-frame point; nullopt outside the grid.
  std::optional<Eigen::Vector2i> WorldToCell(const Eigen::Vector2d& p) const {
    const int ix = static_cast<int>(std::floor((p.x() - origin.x) / resolution_m));
    const int iy = static_cast<int>(std::floor((p.y() - origin.y) / resolution_m));
    if (!Contains(ix, iy)) return std::nullopt;
    return Eigen::Vector2i(ix, iy);
  }
  // Centre of a cell in the map frame.
  Eigen::Vector2d CellCenter(int ix, int iy) const {
    return {origin.x + (ix + 0.5) * resolution_m, origin.y + (iy + 0.5) * resolution_m};
  }
};

}  // namespace mwf
