// Real-data test: graph SLAM on the first part of the Intel Research Lab CARMEN log with seeded
// odometry drift (the protocol of shared/data/README.md, reimplemented here with mwf::Rng).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "bench/eval/trajectory_error.hpp"
#include "core/slam/graph/graph_slam.hpp"
#include "core/types/rng.hpp"
#include "hw/carmen/carmen_log.hpp"

namespace mwf::slam::graph {
namespace {

TEST(GraphSlamData, IntelFirstScansAteBound) {
  const std::string path = MWF_SHARED_DIR "/data/carmen/intel-corrected.log.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "../shared/data absent: " << path;
  std::vector<carmen::LaserRecord> scans = carmen::ReadCarmenLog(path).lasers;
  constexpr std::size_t kScans = 250;
  ASSERT_GT(scans.size(), kScans);
  scans.resize(kScans);
  // Drifting odometry as carmen_degrade.py: per step noise k_t = 0.05, k_r = 0.05, k_rt = 0.02.
  Rng rng(1, "intel-odometry");
  std::vector<Pose2> ref, odom, est;
  Pose2 o = scans[0].laser_pose;
  // bench/carmen_slam/carmen_graph.yaml: 5 cm grids, every scan inserted, loosened priors, strong closures.
  GraphSlamConfig config;
  config.map_resolution_m = 0.05;
  config.motion_filter.max_distance_m = 0.0;
  config.submaps.resolution_m = 0.05;
  config.submaps.coarse_resolution_m = 0.05;
  config.submaps.num_range_data = 30;
  config.real_time_matcher.linear_search_window_m = 0.3;
  config.real_time_matcher.angular_search_window_rad = 0.2;
  config.ceres_matcher.translation_weight = 1.0;
  config.ceres_matcher.rotation_weight = 1.0;
  config.optimization.loop_translation_weight = 500.0;
  config.optimization.loop_rotation_weight = 1000.0;
  GraphSlam slam(config);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (i > 0) {
      Pose2 d = Between(scans[i - 1].laser_pose, scans[i].laser_pose);
      const double dist = std::hypot(d.x, d.y);
      d.x += rng.Normal(0, 0.05 * dist);
      d.y += rng.Normal(0, 0.05 * dist);
      d.theta += rng.Normal(0, 0.05 * std::abs(d.theta) + 0.02 * dist);
      o = o * d;
    }
    ref.push_back(scans[i].laser_pose);
    odom.push_back(o);
    slam.AddScan(scans[i].scan, Odometry{scans[i].scan.stamp_s, o, {}});
  }
  slam.Finish();
  for (const StampedPose& p : slam.Trajectory()) est.push_back(p.pose);
  ASSERT_EQ(est.size(), ref.size());
  const double odom_ate = eval::AlignedAteRmse(ref, odom), slam_ate = eval::AlignedAteRmse(ref, est);
  std::cout << "intel first " << kScans << " scans: odometry ATE " << odom_ate << " m, graph SLAM ATE " << slam_ate << " m\n";
  // Measured 0.714 m (odometry 2.110 m) when written; the bound leaves room for platform noise.
  EXPECT_LT(slam_ate, 1.0);
  EXPECT_LT(slam_ate, 0.5 * odom_ate);
}

}  // namespace
}  // namespace mwf::slam::graph
