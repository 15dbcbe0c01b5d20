// GMapping-style scan matcher (Grisetti, Stachniss, Burgard 2007, §IV; OpenSLAM GMapping's
// ScanMatcher::score / likelihoodAndScore / optimize): each beam end point is scored by the nearest
// occupied cell within a (2k+1)² kernel whose cell one step back along the beam is not occupied
// (so the back side of a wall does not match); distances are to the mean of the end points recorded
// in a cell (GMapping's PointAccumulator). The pose is found by hill climbing with step halving.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/slam/grid/tiled_grid.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::rbpf {

struct MatcherConfig {
  double sigma = 0.05;            // score kernel: exp(-d²/sigma), d in m (GMapping "sigma")
  int kernel_size = 1;            // search window half-size in cells (GMapping "kernelSize")
  double lstep = 0.05;            // initial linear step of the hill climber (m)
  double astep = 0.05;            // initial angular step (rad)
  int iterations = 5;             // number of step halvings (GMapping "iterations")
  double lsigma = 0.075;          // likelihood: -d²/lsigma per beam (GMapping "lsigma")
  double null_likelihood = -0.5;  // per beam with no match, divided by lsigma (GMapping "nullLikelihood")
  // Require the cell one step back along the beam to be unoccupied (GMapping's intent; its code
  // computes that offset in absolute map coordinates, which in effect disables the check).
  bool free_check = true;
  // Coarse-to-fine: the first coarse_levels step sizes of the climb score only the end points at
  // least coarse_point_spacing_m apart (ThinBeams), the finer ones every beam; 0 = GMapping's climb.
  int coarse_levels = 0;
  double coarse_point_spacing_m = 0.1;
  bool operator==(const MatcherConfig&) const = default;
};

// The limits of a MatcherConfig's fields, each passed to `check` (grid::LimitCheck; the one
// statement of them, which the ScanMatcher constructor and CheckRbpfConfig apply).
void CheckMatcherConfig(const MatcherConfig& c, const grid::LimitCheck& check);

// End points and unit directions of the beams used for matching, in the laser frame.
struct MatchBeams {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> dirs;
};

// The beams whose end points lie at least spacing_m from the previous one kept (scan order).
MatchBeams ThinBeams(const MatchBeams& beams, double spacing_m);

struct ScanLikelihood {
  double score = 0.0;           // sum of exp(-d²/sigma) over matched beams
  double log_likelihood = 0.0;  // sum of -d²/lsigma (matched) or null_likelihood/lsigma (unmatched)
  int matched = 0;              // beams with an occupied cell in the kernel
};

// A penalty (score units, >= 0) on a laser pose of the climb; Optimize then maximises the score
// minus it. Used for the motion prior (RbpfConfig::motion_prior_weight).
using ClimbPenalty = std::function<double(const Pose2& laser_pose)>;

struct MatchResult {
  Pose2 laser_pose;
  double score = 0.0;  // the score at laser_pose, without any penalty
  int evaluations = 0;  // number of score evaluations
};

class ScanMatcher {
 public:
  // Throws std::invalid_argument naming the first field out of range (CheckMatcherConfig).
  explicit ScanMatcher(const MatcherConfig& config);
  const MatcherConfig& config() const { return config_; }
  // Score of the beams placed at `laser_pose` (map frame) against `map`.
  double Score(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams) const;
  // Score when it exceeds `threshold` (bit for bit the value Score gives); otherwise some value
  // below `threshold`. Each beam adds at most 1, so the sum stops once even every remaining beam
  // scoring 1 could not lift it past `threshold`: the climb only asks whether a move beats the
  // current score, and most moves fall well short at the coarse step sizes.
  double ScoreAbove(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams,
                    double threshold) const;
  // ScoreAbove over the beams taken in `order` (n beam indices, a permutation; null = 0, 1, …),
  // recording each beam's term exp(−d²/sigma) (0 without a match) in terms[index] when `terms` (n
  // values) is not null; an order needs `terms` (std::invalid_argument otherwise). A sum run to the
  // end is returned in beam-index order whatever the order taken, so it is Score's bit for bit; a
  // sum stopped by the bound is below `threshold`, and the terms of the beams not reached are left
  // as they were. The climb (Optimize) takes the beams that score least at its current pose first.
  double ScoreInOrder(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams,
                      double threshold, const std::uint32_t* order, double* terms) const;
  // Score and log-likelihood of the beams at `laser_pose`.
  ScanLikelihood LikelihoodAndScore(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                    const MatchBeams& beams) const;
  // LikelihoodAndScore's log-likelihood alone (the same value bit for bit, without the score's exp).
  double LogLikelihood(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams) const;
  // Hill climbing from `initial` over x, y, theta (steps halved `iterations` times); returns the
  // best pose found and its score (over `beams`). When `coarse` is given, the first
  // config().coarse_levels step sizes score it instead of `beams` (see MatcherConfig). With a
  // `penalty`, a move is taken when its score minus its penalty beats the current pose's; without
  // one, the climb is GMapping's.
  MatchResult Optimize(const grid::LogOddsGrid& map, const Pose2& initial, const MatchBeams& beams,
                       const MatchBeams* coarse = nullptr, const ClimbPenalty& penalty = {}) const;

 private:
  MatcherConfig config_;
};

}  // namespace mwf::slam::rbpf
