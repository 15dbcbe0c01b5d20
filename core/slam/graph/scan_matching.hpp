// Scan-to-submap matching for local SLAM and loop-closure refinement (Hess et al. 2016, Sec. IV):
// a real-time correlative matcher (Olson 2009, as in Cartographer) seeds a Ceres least-squares
// refinement against the bicubically interpolated grid. Poses are of the base in the grid's frame;
// points are in the base frame.
#pragma once

#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/graph/probability_grid.hpp"
#include "core/slam/graph/range_data.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

struct MatchResult {
  Pose2 pose;
  double score = 0.0;  // mean cell probability of the points (see ScoreMatch), times any cost factor
};

// Mean occupancy probability of the cells the points fall in at `pose` (unknown cells count as
// the grid's min_probability); 0 for an empty cloud.
double ScoreMatch(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& pose);

// Angular step of a search that moves the farthest point by about one cell (Cartographer's rule).
double AngularSearchStep(const PointCloud& points, double resolution_m);

// Exhaustive search over translations (cell steps, ±linear_window) and rotations (AngularSearchStep,
// ±angular_window) around `prediction`; the score is ScoreMatch × exp(-(w_t·|Δt| + w_r·|Δθ|)²).
MatchResult RealTimeCorrelativeMatch(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& prediction,
                                     const RealTimeMatcherConfig& config);

// Ceres refinement from `initial`: residuals occupied_space_weight/√n · (1 - P(T·p)) per point with P
// bicubically interpolated, plus translation_weight·(t - target.t) and rotation_weight·(θ - target.θ).
// Returns the refined pose (single-threaded, deterministic).
Pose2 CeresMatch(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& target, const Pose2& initial,
                 const CeresMatcherConfig& config);

}  // namespace mwf::slam::graph
