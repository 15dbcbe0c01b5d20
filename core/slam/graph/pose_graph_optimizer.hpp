// Sparse pose adjustment of an SE(2) pose graph with Ceres (Hess et al. 2016, Sec. V-A; Konolige et
// al. 2010, SPA): relative-pose residuals, Huber loss on the robust (loop-closure) ones.
#pragma once

#include <vector>

#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

// Measured pose of `to` in the frame of `from`, with 1/σ weights; robust ones get a Huber loss.
struct PoseConstraint {
  int from = 0;
  int to = 0;
  Pose2 relative;
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  bool robust = false;
};

struct OptimizerSummary {
  bool converged = false;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
};

// Minimises Σ ρ(|W·(from⁻¹∘to ⊖ relative)|²) over `poses`, holding poses[fixed] constant; ρ is the
// Huber loss with scale huber_scale for robust constraints, the identity otherwise. Single-threaded
// Ceres (deterministic). Constraints naming a pose out of range throw std::out_of_range.
OptimizerSummary OptimizePoses(std::vector<Pose2>& poses, const std::vector<PoseConstraint>& constraints, int fixed,
                               int max_num_iterations, double huber_scale);

}  // namespace mwf::slam::graph
