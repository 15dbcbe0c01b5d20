// Range data and scan preprocessing for the graph back end (Hess et al. 2016, Sec. IV-A: range
// limits and voxel filtering; Cartographer's adaptive voxel filter).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/slam/graph/graph_slam_config.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

using PointCloud = std::vector<Eigen::Vector2d>;

// One scan in a common frame: the sensor origin, the returns (hits) and the ends of free-space rays
// with no hit (misses).
struct RangeData {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  PointCloud returns;
  PointCloud misses;
};

// Converts a scan into the base frame: returns within [min_range, max_range]; valid returns beyond
// max_range and (when missing_data_ray_length_m > 0) no-returns become misses at that ray length.
RangeData ScanToRangeData(const LaserScan& scan, const Pose2& laser_in_base, const PreprocessConfig& config);

// Keeps the first point (in input order) of every voxel of edge `size_m`; size 0 keeps all.
PointCloud VoxelFilter(const PointCloud& points, double size_m);

// Cartographer's adaptive voxel filter: drops points farther than max_range from the origin, then
// uses the largest voxel size ≤ max_length that still leaves ≥ min_num_points (binary search,
// ratio 1.1); clouds already at or below min_num_points are returned unfiltered.
PointCloud AdaptiveVoxelFilter(const PointCloud& points, double max_length_m, int min_num_points,
                               double max_range_m);

// Applies `pose` to every point.
PointCloud TransformCloud(const PointCloud& points, const Pose2& pose);
// Applies `pose` to origin, returns and misses.
RangeData TransformRangeData(const RangeData& data, const Pose2& pose);

}  // namespace mwf::slam::graph
