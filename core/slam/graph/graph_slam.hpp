// The Cartographer-class "graph" SLAM back end behind mwf::slam::Slam (Hess, Kohler, Rapp, Andor
// 2016, "Real-time loop closure in 2D LIDAR SLAM"; paper Sec. II-B/III). Local SLAM with submaps and
// Ceres scan matching, global SLAM with a branch-and-bound loop closer and a Ceres pose graph.
// Single-threaded and synchronous: the same inputs give the same map.
#pragma once

#include <memory>

#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/graph/local_trajectory_builder.hpp"
#include "core/slam/graph/pose_graph.hpp"
#include "core/slam/slam.hpp"

namespace mwf::slam::graph {

// Scans that are inconsistent, have a non-finite stamp or go back in time are skipped (counted as
// scans_skipped); odometry jumps and missing odometry are handled by LocalTrajectoryBuilder.
class GraphSlam final : public Slam {
 public:
  // Validates the config (throws config::ConfigError when out of range).
  explicit GraphSlam(const GraphSlamConfig& config);

  // Throws GridMemoryError when a submap grid would pass submaps.max_extent_m or
  // max_grid_memory_mb, or when, after the scan was added, all submaps together hold more than
  // submaps.max_total_memory_mb (the scan stays added; every later scan with a new node throws too).
  void AddScan(const LaserScan& scan, const Odometry& odom_at_scan) override;
  void Finish() override;
  Pose2 CurrentPose() const override;
  std::vector<StampedPose> Trajectory() const override;
  OccupancyGrid Map() const override;
  SlamStats Stats() const override;
  std::string Name() const override { return "graph"; }

  const PoseGraph& pose_graph() const { return pose_graph_; }

 private:
  struct ScanPose {
    double stamp_s;
    Pose2 local_pose;
    int node;  // latest node at or before this scan (-1: none yet)
  };
  Pose2 GlobalPose(const ScanPose& s) const;
  // Throws GridMemoryError when the submaps hold more than submaps.max_total_memory_mb.
  void CheckTotalMemory() const;

  GraphSlamConfig config_;
  LocalTrajectoryBuilder local_;
  PoseGraph pose_graph_;
  std::vector<ScanPose> scans_;
  bool have_stamp_ = false;
  double last_stamp_s_ = 0.0;
  int scans_skipped_ = 0;
  int scans_matched_ = 0;
  int local_matches_rejected_ = 0;
  int odom_missing_ = 0;  // scans with non-finite odometry (dropped before the first odometry pose)
  int odom_jumps_ = 0;    // odometry steps beyond odom_jump_m / odom_jump_rad
};

}  // namespace mwf::slam::graph

namespace mwf::slam {

// Factory for `--slam graph` (config read with graph::LoadGraphSlamConfig).
std::unique_ptr<Slam> MakeGraphSlam(const graph::GraphSlamConfig& config);

}  // namespace mwf::slam
