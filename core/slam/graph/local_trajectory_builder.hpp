// Local SLAM (Hess et al. 2016, Sec. IV): each scan is matched against the matching submap from the
// odometry prediction (real-time correlative search, then Ceres), and inserted into the active
// submaps when the motion filter lets it through.
#pragma once

#include <optional>
#include <vector>

#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/graph/range_data.hpp"
#include "core/slam/graph/submap.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

class LocalTrajectoryBuilder {
 public:
  explicit LocalTrajectoryBuilder(const GraphSlamConfig& config);

  struct Result {
    Pose2 local_pose;         // base pose in the local SLAM frame
    bool inserted = false;    // passed the motion filter and went into the submaps
    PointCloud matching_points;  // adaptive-voxel-filtered returns, base frame (when inserted)
    ActiveSubmaps::InsertResult insertion;
    bool matched = false;        // a scan match was run
    bool match_rejected = false;  // its score was below local_min_score: the prediction was kept
    double score = 0.0;
    bool odom_jump = false;     // the odometry step passed odom_jump_m / odom_jump_rad: zero motion was used
    bool odom_missing = false;  // the odometry pose was not finite: zero motion was used
  };

  // Processes one scan given as range data in the base frame, with the odometry pose at its stamp
  // (non-finite when missing). The local frame starts at the first odometry pose (identity when it
  // is missing). A jump or missing odometry predicts zero motion and the scan is matched at once.
  Result AddRangeData(double stamp_s, const RangeData& data_in_base, const Pose2& odom_pose);
  const std::vector<std::shared_ptr<Submap>>& submaps() const { return submaps_.all(); }

 private:
  bool MotionFilterPasses(double stamp_s, const Pose2& pose) const;

  GraphSlamConfig config_;
  ActiveSubmaps submaps_;
  std::optional<Pose2> last_local_;  // pose of the last scan
  std::optional<Pose2> last_odom_, local_at_last_odom_;  // odometry and pose of the last scan with odometry
  std::optional<Pose2> last_inserted_pose_;
  double last_inserted_stamp_s_ = 0.0;
  std::optional<double> last_match_stamp_s_;
};

}  // namespace mwf::slam::graph
