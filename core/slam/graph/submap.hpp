// Submaps (Hess et al. 2016, Sec. III-B/IV): probability grids built from a fixed number of range
// data, two active at a time; scans are matched against the older one, which is finished when it
// holds twice the number (Cartographer's ActiveSubmaps2D).
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/graph/probability_grid.hpp"
#include "core/slam/graph/range_data.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

// Inserts range data given in the grid's frame: the cell of every return gets the hit update, every
// other cell on the rays origin→return and origin→miss (miss end cells included) the miss update;
// each cell is updated at most once per call, hits first. Grows the grid as needed.
void InsertRangeData(const RangeData& data, const UpdateTable& hit_table, const UpdateTable& miss_table,
                     ProbabilityGrid& grid);

// Calls visit(ix, iy) for every cell the segment a→b crosses (grid cell coordinates, i.e. metres
// divided by the resolution from the grid origin), from a's cell to b's cell inclusive.
template <class Visit>
void TraverseCells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit);

struct Submap {
  Submap(const Pose2& local_pose_in, const SubmapConfig& config);
  Pose2 local_pose;        // submap frame in the local SLAM frame (a translation: grids stay axis-aligned)
  ProbabilityGrid fine;    // at SubmapConfig::resolution_m
  ProbabilityGrid coarse;  // at SubmapConfig::coarse_resolution_m
  int num_range_data = 0;
  bool finished = false;
};

class ActiveSubmaps {
 public:
  explicit ActiveSubmaps(const SubmapConfig& config);
  // Indices (into all()) of the submaps a range datum was inserted into, and the submap finished by it.
  struct InsertResult {
    std::vector<int> inserted;
    int finished = -1;
  };
  // Inserts range data given in the local frame, starting a new submap at data.origin when the newest
  // one is full and finishing the older one at twice the size.
  InsertResult Insert(const RangeData& data_in_local);
  // Submap scans are matched against (the older active one); nullptr before any insertion.
  const Submap* matching() const;
  const std::vector<std::shared_ptr<Submap>>& all() const { return all_; }

 private:
  SubmapConfig config_;
  UpdateTable hit_table_, miss_table_;
  std::vector<std::shared_ptr<Submap>> all_;
  std::vector<int> active_;
};

template <class Visit>
void TraverseCells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) {
  // Amanatides & Woo 1987 voxel traversal.
  int ix = static_cast<int>(std::floor(a.x())), iy = static_cast<int>(std::floor(a.y()));
  const int ex = static_cast<int>(std::floor(b.x())), ey = static_cast<int>(std::floor(b.y()));
  const Eigen::Vector2d d = b - a;
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double tdx = d.x() != 0 ? std::abs(1.0 / d.x()) : inf;
  const double tdy = d.y() != 0 ? std::abs(1.0 / d.y()) : inf;
  double tx = d.x() != 0 ? ((sx > 0 ? (ix + 1 - a.x()) : (a.x() - ix)) * tdx) : inf;
  double ty = d.y() != 0 ? ((sy > 0 ? (iy + 1 - a.y()) : (a.y() - iy)) * tdy) : inf;
  const int max_steps = std::abs(ex - ix) + std::abs(ey - iy);
  visit(ix, iy);
  for (int step = 0; step < max_steps; ++step) {
    if (tx < ty) {
      ix += sx;
      tx += tdx;
    } else {
      iy += sy;
      ty += tdy;
    }
    visit(ix, iy);
    if (ix == ex && iy == ey) break;
  }
}

}  // namespace mwf::slam::graph
