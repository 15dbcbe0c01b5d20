// ADNN map error (paper "Evaluation metric"; Santos, Portugal, Rocha 2013, "An evaluation of 2D SLAM
// techniques available in ROS"): occupied cells of both maps become points; the estimate is
// registered to the ground truth coarsely by PCA (centroids, angle between the first
// eigenvectors, both 180° candidates) and finely by point-to-point ICP (kd-tree); ADNN is the mean
// distance from each ground-truth point to its nearest estimated point. The reverse direction
// (estimate → ground truth) is reported as well: it is what catches ghost points left by people.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/types/occupancy_grid.hpp"
#include "core/types/pose2.hpp"

namespace mwf::eval {

using Points = std::vector<Eigen::Vector2d>;

struct AdnnConfig {
  double occupied_thresh = 0.65;  // a cell with p >= this is an occupied point
  bool register_maps = true;      // false: compare in the maps' own frames (no PCA, no ICP)
  bool try_identity = true;       // also start ICP from the identity (maps already near each other)
  int icp_max_iterations = 100;
  double icp_max_correspondence_m = 1.0;  // pairs farther apart are ignored by ICP
  double icp_tolerance_m = 1e-6;          // stop when the transform moves less than this
  // Further ICP starts (estimate → ground truth), e.g. the robot's start pose in the world when the
  // estimate is in the SLAM map frame: useful when PCA axes are ambiguous (square rooms).
  std::vector<Pose2> extra_starts;
};

// Result of registering `moving` onto `reference`.
struct Registration {
  Pose2 moving_to_reference;   // apply to moving points to put them in the reference frame
  double residual_m = 0.0;     // mean distance of ICP's inlier pairs at the end
  int iterations = 0;
  int inliers = 0;
  double score_m = 0.0;        // mean of the two ADNN directions at the end (candidate choice)
};

struct AdnnResult {
  double gt_to_est_m = 0.0;  // ADNN as the paper: mean over ground-truth points (metres)
  double est_to_gt_m = 0.0;  // reverse direction: mean over estimated points (metres)
  std::size_t gt_points = 0;
  std::size_t est_points = 0;
  Pose2 est_to_gt;           // registration applied to the estimate (identity when disabled)
  double icp_residual_m = 0.0;
  int icp_iterations = 0;
};

// Centres of cells with p >= occupied_thresh, in the map frame (row-major order).
Points OccupiedPoints(const OccupancyGrid& grid, double occupied_thresh = 0.65);
// The two coarse PCA guesses (first-eigenvector angles θ and θ + π) taking `moving` onto
// `reference`: centroids matched, first principal axes aligned. Needs ≥ 2 points each.
std::vector<Pose2> PcaCandidates(const Points& reference, const Points& moving);
// Point-to-point ICP of `moving` onto `reference` from `initial` (closed-form SE(2) per iteration).
Registration Icp(const Points& reference, const Points& moving, const Pose2& initial, const AdnnConfig& config);
// Registration of `moving` onto `reference`: ICP from every PCA candidate (and the identity when
// config.try_identity, and each of config.extra_starts), keeping the lowest score.
Registration Register(const Points& reference, const Points& moving, const AdnnConfig& config);
// Mean distance from each point of `from` to its nearest point of `to` (kd-tree); 0 for empty
// `from`, throws std::invalid_argument for empty `to` with non-empty `from`.
double MeanNearestDistance(const Points& from, const Points& to);
// ADNN of point sets (both directions, after registration unless disabled). Throws
// std::invalid_argument when either set is empty.
AdnnResult ComputeAdnn(const Points& gt, const Points& est, const AdnnConfig& config = {});
// ADNN of two grids (occupied cells as points).
AdnnResult ComputeAdnn(const OccupancyGrid& gt, const OccupancyGrid& est, const AdnnConfig& config = {});
// One JSON object: adnn_cm, adnn_reverse_cm, points, transform, residual (icp_residual_cm -1 when
// ICP found no pairs); centimetres with 4 decimals, the transform with 6 (bench/export/json_io.hpp).
nlohmann::ordered_json AdnnToJson(const AdnnResult& r);

}  // namespace mwf::eval
