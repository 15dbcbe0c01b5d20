#include "core/slam/graph/submap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mwf::slam::graph {

void InsertRangeData(const RangeData& data, const UpdateTable& hit_table, const UpdateTable& miss_table,
                     ProbabilityGrid& grid) {
  Eigen::Vector2d lo = data.origin, hi = data.origin;
  for (const auto* cloud : {&data.returns, &data.misses}) {
    for (const Eigen::Vector2d& p : *cloud) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  grid.GrowToInclude(lo, hi);
  const double inv_res = 1.0 / grid.resolution();
  const Eigen::Vector2d start = (data.origin - grid.origin()) * inv_res;
  for (const Eigen::Vector2d& p : data.returns) {
    const Eigen::Vector2i c = grid.CellIndex(p);
    grid.ApplyUpdate(c.x(), c.y(), hit_table);
  }
  for (const Eigen::Vector2d& p : data.returns) {
    const Eigen::Vector2i end = grid.CellIndex(p);
    TraverseCells(start, (p - grid.origin()) * inv_res, [&](int ix, int iy) {
      if ((ix != end.x() || iy != end.y()) && grid.Contains(ix, iy)) grid.ApplyUpdate(ix, iy, miss_table);
    });
  }
  for (const Eigen::Vector2d& p : data.misses) {
    TraverseCells(start, (p - grid.origin()) * inv_res, [&](int ix, int iy) {
      if (grid.Contains(ix, iy)) grid.ApplyUpdate(ix, iy, miss_table);
    });
  }
  grid.FinishUpdate();
}

Submap::Submap(const Pose2& local_pose_in, const SubmapConfig& c)
    : local_pose(local_pose_in),
      fine(c.resolution_m, c.min_probability, c.max_probability, GridLimits{c.max_extent_m, c.max_grid_memory_mb}),
      coarse(c.coarse_resolution_m, c.min_probability, c.max_probability,
             GridLimits{c.max_extent_m, c.max_grid_memory_mb}) {}

ActiveSubmaps::ActiveSubmaps(const SubmapConfig& config) : config_(config) {
  const ProbabilityGrid probe(config.resolution_m, config.min_probability, config.max_probability);
  hit_table_ = probe.ComputeUpdateTable(Odds(config.hit_probability));
  miss_table_ = probe.ComputeUpdateTable(Odds(config.miss_probability));
}

ActiveSubmaps::InsertResult ActiveSubmaps::Insert(const RangeData& data) {
  if (active_.empty() || all_[active_.back()]->num_range_data >= config_.num_range_data) {
    if (active_.size() >= 2) active_.erase(active_.begin());
    all_.push_back(std::make_shared<Submap>(Pose2{data.origin.x(), data.origin.y(), 0.0}, config_));
    active_.push_back(static_cast<int>(all_.size()) - 1);
  }
  InsertResult result;
  for (const int index : active_) {
    Submap& s = *all_[index];
    const RangeData in_submap = TransformRangeData(data, s.local_pose.Inverse());
    InsertRangeData(in_submap, hit_table_, miss_table_, s.fine);
    InsertRangeData(in_submap, hit_table_, miss_table_, s.coarse);
    ++s.num_range_data;
    result.inserted.push_back(index);
  }
  Submap& front = *all_[active_.front()];
  if (!front.finished && front.num_range_data >= 2 * config_.num_range_data) {
    front.finished = true;
    result.finished = active_.front();
  }
  return result;
}

const Submap* ActiveSubmaps::matching() const { return active_.empty() ? nullptr : all_[active_.front()].get(); }

}  // namespace mwf::slam::graph
