// Laser odometry from local SLAM with a constant-velocity prediction (laser_odometry.hpp).
#include "core/slam/graph/laser_odometry.hpp"

#include <algorithm>

#include "core/slam/graph/local_trajectory_builder.hpp"
#include "core/slam/graph/range_data.hpp"

namespace mwf::slam::graph {

std::vector<Pose2> LaserOdometry(const std::vector<LaserScan>& scans, GraphSlamConfig config) {
  config.match_interval_s = 0.0;  // every scan matched: the prediction's step is always between matches
  LocalTrajectoryBuilder local(config);
  std::vector<Pose2> poses;
  poses.reserve(scans.size());
  Pose2 predicted;  // the odometry given to local SLAM: the constant-velocity steps integrated
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const LaserScan& s = scans[k];
    if (k >= 2) {
      const Pose2 step = Between(poses[k - 2], poses[k - 1]);
      const double dt0 = scans[k - 1].stamp_s - scans[k - 2].stamp_s;
      const double dt1 = s.stamp_s - scans[k - 1].stamp_s;
      const double u = dt0 > 0.0 ? std::min(dt1 / dt0, 2.0) : 1.0;
      predicted = predicted * Pose2{u * step.x, u * step.y, u * step.theta};
    }
    poses.push_back(
        local.AddRangeData(s.stamp_s, ScanToRangeData(s, config.laser_in_base, config.preprocess), predicted).local_pose);
  }
  return poses;
}

}  // namespace mwf::slam::graph
