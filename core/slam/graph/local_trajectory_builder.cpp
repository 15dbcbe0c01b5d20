#include "core/slam/graph/local_trajectory_builder.hpp"

#include <cmath>

#include "core/slam/graph/scan_matching.hpp"

namespace mwf::slam::graph {

LocalTrajectoryBuilder::LocalTrajectoryBuilder(const GraphSlamConfig& config)
    : config_(config), submaps_(config.submaps) {}

bool LocalTrajectoryBuilder::MotionFilterPasses(double stamp_s, const Pose2& pose) const {
  if (!last_inserted_pose_) return true;
  const MotionFilterConfig& m = config_.motion_filter;
  const Pose2 d = Between(*last_inserted_pose_, pose);
  return stamp_s - last_inserted_stamp_s_ > m.max_time_s || std::hypot(d.x, d.y) > m.max_distance_m ||
         std::abs(d.theta) > m.max_angle_rad;
}

LocalTrajectoryBuilder::Result LocalTrajectoryBuilder::AddRangeData(double stamp_s, const RangeData& data,
                                                                    const Pose2& odom_pose) {
  Result result;
  // Predict from the odometry increment; the local frame starts at the first odometry pose.
  const bool odom_finite = IsFinite(odom_pose);
  Pose2 prediction;
  if (!odom_finite) {
    result.odom_missing = true;
    prediction = last_local_.value_or(Pose2{});
  } else if (!last_local_) {
    prediction = odom_pose;
  } else if (!last_odom_) {
    prediction = *last_local_;  // odometry starts after the first scans: nothing to take a step from
  } else {
    // The step is applied to the pose of the scan it starts from (the last with odometry).
    const Pose2 step = Between(*last_odom_, odom_pose);
    // Written so that a non-finite step (overflow) counts as a jump.
    const bool plausible =
        std::hypot(step.x, step.y) <= config_.odom_jump_m && std::abs(step.theta) <= config_.odom_jump_rad;
    result.odom_jump = !plausible;
    prediction = plausible ? *local_at_last_odom_ * step : *last_local_;
  }
  const bool bad_odom = result.odom_missing || result.odom_jump;
  constexpr double kStampTolerance = 1e-6;  // a 40 Hz stamp sequence matches every 4th scan at 0.1 s
  if (!bad_odom && last_match_stamp_s_ && stamp_s - *last_match_stamp_s_ < config_.match_interval_s - kStampTolerance) {
    // Between matches: placed by odometry, not inserted (the next matched scan carries on from here).
    last_local_ = local_at_last_odom_ = prediction;
    last_odom_ = odom_pose;
    result.local_pose = prediction;
    return result;
  }
  last_match_stamp_s_ = stamp_s;
  PointCloud points = AdaptiveVoxelFilter(data.returns, config_.preprocess.adaptive_max_length_m,
                                          config_.preprocess.adaptive_min_num_points,
                                          config_.preprocess.adaptive_max_range_m);
  Pose2 pose = prediction;
  const Submap* matching = submaps_.matching();
  constexpr std::size_t kMinPointsToMatch = 3;
  if (matching != nullptr && points.size() >= kMinPointsToMatch) {
    const Pose2 to_submap = matching->local_pose.Inverse();
    const Pose2 predicted_in_submap = to_submap * prediction;
    Pose2 estimate = predicted_in_submap;
    if (config_.real_time_matcher.enabled) {
      estimate = RealTimeCorrelativeMatch(matching->coarse, points, predicted_in_submap, config_.real_time_matcher).pose;
    }
    // Coarse then fine refinement; as in Cartographer the translation is regularised toward the
    // odometry prediction (what keeps a featureless corridor sane), the rotation toward the
    // correlative result. After a jump or missing odometry the prediction is only the last pose, so
    // both are regularised toward the correlative result.
    const Pose2 target =
        bad_odom ? estimate : Pose2{predicted_in_submap.x, predicted_in_submap.y, estimate.theta};
    estimate = CeresMatch(matching->coarse, points, target, estimate, config_.ceres_matcher);
    estimate = CeresMatch(matching->fine, points, target, estimate, config_.ceres_matcher);
    result.matched = true;
    result.score = ScoreMatch(matching->coarse, points, estimate);
    if (result.score < config_.ceres_matcher.local_min_score) {
      result.match_rejected = true;
    } else {
      pose = matching->local_pose * estimate;
    }
  }
  last_local_ = pose;
  if (odom_finite) {
    last_odom_ = odom_pose;
    local_at_last_odom_ = pose;
  }
  result.local_pose = pose;
  if (!MotionFilterPasses(stamp_s, pose)) return result;
  last_inserted_pose_ = pose;
  last_inserted_stamp_s_ = stamp_s;
  RangeData filtered{data.origin, VoxelFilter(data.returns, config_.preprocess.voxel_filter_size_m), data.misses};
  result.insertion = submaps_.Insert(TransformRangeData(filtered, pose));
  result.inserted = true;
  result.matching_points = std::move(points);
  return result;
}

}  // namespace mwf::slam::graph
