// Laser odometry: the scanner's motion from its scans alone, for recordings without wheel odometry
// (bench/eval_tracking runs the people tracker in its frame). Each scan is matched by the local
// SLAM of the graph back end (local_trajectory_builder.hpp, Hess et al. 2016 Sec. IV) against its
// submap, from a constant-velocity prediction.
#pragma once

#include <vector>

#include "core/slam/graph/graph_slam_config.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

// Base poses in the local SLAM frame, one per scan (time-ordered), with the laser at
// config.laser_in_base. Every scan is matched (match_interval_s is set to 0), and local SLAM is given
// as odometry the constant-velocity steps integrated: the last estimated step, scaled to the scan
// period (at most twice the last one). A stretch where the scans constrain the motion little (open
// ground, a long corridor) then keeps the robot's speed instead of stopping it.
std::vector<Pose2> LaserOdometry(const std::vector<LaserScan>& scans, GraphSlamConfig config = {});

}  // namespace mwf::slam::graph
