// Trajectory error of a 2-D estimate against a reference, with exactly the definitions of
// shared/tools/ate.py: association by nearest stamp (within max_dt, at most one estimate pose per
// reference pose) or by index; ATE after the least-squares rigid SE(2) alignment of positions
// (Horn / Umeyama in 2-D, no scale); RPE over pose pairs ≥ rpe_delta_m apart along the reference
// path (Kümmerle et al. 2009, "On measuring the accuracy of SLAM algorithms").
#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/slam/slam.hpp"
#include "core/types/pose2.hpp"

namespace mwf::eval {

using slam::StampedPose;

struct TrajectoryErrorConfig {
  enum class Association { kAuto, kTime, kIndex };
  Association association = Association::kAuto;  // auto: index if any stamp repeats, else time
  double max_dt_s = 1e-3;
  double rpe_delta_m = 1.0;  // 0 turns RPE off
  bool align = true;
};

struct TrajectoryError {
  std::size_t matched = 0;
  bool aligned = false;
  bool by_index = false;
  Pose2 alignment;  // applied to the estimate (identity when align is false)
  double ate_rmse_m = 0, ate_mean_m = 0, ate_median_m = 0, ate_max_m = 0;
  double rot_mean_abs_deg = 0, rot_rmse_deg = 0;
  std::size_t rpe_pairs = 0;
  double rpe_trans_mean_m = 0, rpe_trans_std_m = 0, rpe_rot_mean_deg = 0, rpe_rot_std_deg = 0;
};

// Pairs (reference index, estimate index) in reference order, as ate.py's associate().
std::vector<std::pair<std::size_t, std::size_t>> AssociatePoses(const std::vector<StampedPose>& ref,
                                                                const std::vector<StampedPose>& est,
                                                                const TrajectoryErrorConfig& config);
// The rigid transform T minimising Σ |ref_i − T est_i|² over paired positions (needs ≥ 1 pair).
Pose2 AlignSe2(const std::vector<Eigen::Vector2d>& ref, const std::vector<Eigen::Vector2d>& est);
// ATE and RPE; throws std::invalid_argument when fewer than 2 poses associate (or index
// association gets unequal lengths).
TrajectoryError ComputeTrajectoryError(const std::vector<StampedPose>& ref, const std::vector<StampedPose>& est,
                                       const TrajectoryErrorConfig& config = {});
// ATE RMSE (m) of an unstamped estimate: pose i of `est` against pose i of `ref` (index association,
// ComputeTrajectoryError's ate_rmse_m with rigid alignment). Throws std::invalid_argument when the
// lengths differ or fewer than 2 poses are given.
double AlignedAteRmse(const std::vector<Pose2>& ref, const std::vector<Pose2>& est);
// One JSON object with ate.py's key names; lengths and angles with 6 decimals (bench/export/json_io.hpp).
nlohmann::ordered_json TrajectoryErrorToJson(const TrajectoryError& e);

}  // namespace mwf::eval
