// Configuration of the GMapping-class RBPF back end. Defaults are OpenSLAM GMapping's (slam_gmapping
// parameters) except the map resolution, which is the paper's 0.02 m (Table II / §III).
#pragma once

#include <cstdint>
#include <string>

#include "core/config/yaml_reader.hpp"
#include "core/slam/grid/tiled_grid.hpp"
#include "core/slam/rbpf/motion_model.hpp"
#include "core/slam/rbpf/scan_matcher.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::rbpf {

// How a particle's new pose is proposed (Grisetti, Stachniss, Burgard 2007):
//  kGaussian: climb from the odometry prediction to the scan-match mode, draw the pose from the
//    Gaussian fitted around that mode and weight the particle by η (§IV, gaussian_proposal.hpp). A
//    match at or below minimum_score falls back to a motion-model sample weighted by its likelihood.
//    After bad odometry (jump or missing) the climb starts from the motion sample instead, whose
//    extra noise spreads the particles' searches.
//  kGmapping: as OpenSLAM GMapping's code: draw from the motion model, climb from that sample and
//    weight by the likelihood at the pose reached.
enum class Proposal { kGaussian, kGmapping };
const char* ToString(Proposal p);

struct RbpfConfig {
  int particles = 30;                // GMapping "particles"
  Proposal proposal = Proposal::kGaussian;
  double proposal_step_m = 0.0;      // spacing of the Gaussian's K poses in x, y; 0 = one map cell
  double proposal_step_rad = 0.0;    // ... in θ; 0 = the turn that moves a point 2 m away by proposal_step_m
  grid::GridConfig grid;             // resolution_m 0.02 (GMapping "delta" = 0.05), log-odds, memory bound
  MatcherConfig matcher;             // sigma, kernelSize, lstep, astep, iterations, lsigma, nullLikelihood
  MotionNoise motion;                // srr, srt, str, stt
  double ogain = 3.0;                // weight smoothing: w ∝ exp((l − lmax) / (ogain·N))
  int lskip = 0;                     // use every (lskip+1)-th beam for matching and weighting
  // Of those, match only end points at least this far from the previous one kept, in scan order
  // (0 = all). Dense scanners put several end points per cell on near surfaces; thinning them to a
  // spacing keeps sparse far points, which lskip would drop too.
  double match_point_spacing_m = 0.0;
  double minimum_score = 0.0;        // accept a scan match only when its score is above this
  // The climb from the odometry prediction maximises score + w·log p(x | x_{t−1}, u), the motion
  // model's log-density (−½ Σ (e/σ)², 0 at the prediction), with w this weight in score units: the
  // mode of the proposal's product of scan likelihood and motion prior (Grisetti et al. 2007 §IV),
  // which GMapping approximates by the score's mode alone (w = 0). Where the scan constrains a
  // direction weakly (a long plain corridor) the score is nearly flat along it, and without the
  // prior each update's climb moves the pose by the map's discretisation noise there; with frequent
  // updates that adds up (core/slam/rbpf/README.md). Used by the Gaussian proposal only (GMapping's
  // climbs from a motion sample), and not after bad odometry, whose prediction is not trusted.
  double motion_prior_weight = 0.0;
  double linear_update_m = 1.0;      // process a scan after the robot moved this far ...
  double angular_update_rad = 0.5;   // ... or turned this much (and always the first scan)
  double temporal_update_s = -1.0;   // ... or more than this passed since the last (GMapping temporalUpdate; < 0 = never)
  double resample_threshold = 0.5;   // resample when N_eff / N < this
  double max_range_m = 80.0;         // beams beyond this (or the scan's range_max) are ignored
  double max_urange_m = 80.0;        // usable range: longer beams only clear space up to it
  Pose2 laser_in_base;          // pose of the laser frame in the base frame (set by slam::MakeSlam)
  // Bad odometry: a step longer than odom_jump_m or turning more than odom_jump_rad between two
  // scans is a jump; it and missing (non-finite) odometry are replaced by zero motion with extra
  // Gaussian noise of the given std-devs, and the scan is processed (matched) at once.
  double odom_jump_m = 3.0;
  double odom_jump_rad = 2.0;
  double jump_sigma_xy_m = 0.5;
  double jump_sigma_theta_rad = 0.3;
  double missing_sigma_xy_m = 0.2;
  double missing_sigma_theta_rad = 0.1;
  // Threads (the calling one included) that scan-match and map-insert the particles of an update
  // and score the grid of the search after an odometry fault (relocalization.hpp). The result is
  // the same bit for bit for any number.
  int threads = 1;
  std::uint64_t seed = 1;            // random streams derive from (seed, "rbpf")
  bool operator==(const RbpfConfig&) const = default;
};

// The valid ranges of all fields (grid's and matcher's included), each passed to `check` with its key
// path as in the YAML file ("matcher.sigma"): the one statement of them, which the loader and the
// RbpfSlam constructor both apply.
void CheckRbpfConfig(const RbpfConfig& c, const grid::LimitCheck& check);
// Throws std::invalid_argument naming the first field out of range.
void CheckRbpfConfig(const RbpfConfig& c);

// Reads an RbpfConfig from a mapping (keys as the field names, nested `grid`, `matcher`, `motion`;
// not laser_in_base, which is the run's: slam::MakeSlam sets it), starting from `defaults`; unknown keys, values of the wrong
// type and values outside CheckRbpfConfig's limits throw config::ConfigError naming file:line:col
// and key.
RbpfConfig LoadRbpfConfig(config::MapReader& reader, const RbpfConfig& defaults = {});
// The mapping LoadRbpfConfig reads, every key written: LoadRbpfConfig(ToYaml(c)) == c.
YAML::Node ToYaml(const RbpfConfig& c);

}  // namespace mwf::slam::rbpf
