#include "core/slam/rbpf/rbpf_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mwf::slam::rbpf {
namespace {

void Need(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("rbpf config: ") + what);
}
bool Finite(double v) { return std::isfinite(v); }

}  // namespace

const char* ToString(Proposal p) { return p == Proposal::kGaussian ? "gaussian" : "gmapping"; }

void CheckRbpfConfig(const RbpfConfig& c) {
  Need(c.particles >= 1 && c.particles <= 10000, "particles must be in [1, 10000]");
  Need(c.proposal == Proposal::kGaussian || c.proposal == Proposal::kGmapping, "proposal must be gaussian or gmapping");
  Need(Finite(c.proposal_step_m) && c.proposal_step_m >= 0 && Finite(c.proposal_step_rad) && c.proposal_step_rad >= 0,
       "proposal_step_m and proposal_step_rad must be >= 0");
  grid::CheckGridConfig(c.grid);
  const MatcherConfig& m = c.matcher;
  Need(Finite(m.sigma) && m.sigma > 0, "matcher.sigma must be > 0");
  Need(m.kernel_size >= 0 && m.kernel_size <= 10, "matcher.kernel_size must be in [0, 10]");
  Need(Finite(m.lstep) && m.lstep > 0 && Finite(m.astep) && m.astep > 0, "matcher.lstep and astep must be > 0");
  Need(m.iterations >= 0 && m.iterations <= 30, "matcher.iterations must be in [0, 30]");
  Need(Finite(m.lsigma) && m.lsigma > 0, "matcher.lsigma must be > 0");
  Need(Finite(m.null_likelihood) && m.null_likelihood <= 0, "matcher.null_likelihood must be <= 0");
  Need(m.coarse_levels >= 0 && m.coarse_levels <= 31, "matcher.coarse_levels must be in [0, 31]");
  Need(Finite(m.coarse_point_spacing_m) && m.coarse_point_spacing_m >= 0, "matcher.coarse_point_spacing_m must be >= 0");
  const MotionNoise& n = c.motion;
  Need(Finite(n.srr) && Finite(n.srt) && Finite(n.str) && Finite(n.stt) && n.srr >= 0 && n.srt >= 0 &&
           n.str >= 0 && n.stt >= 0,
       "motion.srr, srt, str, stt must be >= 0");
  Need(Finite(c.ogain) && c.ogain > 0, "ogain must be > 0");
  Need(c.lskip >= 0 && c.lskip <= 1000, "lskip must be in [0, 1000]");
  Need(c.threads >= 1 && c.threads <= 256, "threads must be in [1, 256]");
  Need(Finite(c.match_point_spacing_m) && c.match_point_spacing_m >= 0, "match_point_spacing_m must be >= 0");
  Need(Finite(c.minimum_score), "minimum_score must be finite");
  Need(Finite(c.motion_prior_weight) && c.motion_prior_weight >= 0, "motion_prior_weight must be >= 0");
  Need(Finite(c.linear_update_m) && c.linear_update_m >= 0, "linear_update_m must be >= 0");
  Need(Finite(c.angular_update_rad) && c.angular_update_rad >= 0, "angular_update_rad must be >= 0");
  Need(Finite(c.temporal_update_s), "temporal_update_s must be finite");
  Need(Finite(c.resample_threshold) && c.resample_threshold >= 0 && c.resample_threshold <= 1,
       "resample_threshold must be in [0, 1]");
  Need(Finite(c.max_range_m) && c.max_range_m > 0, "max_range_m must be > 0");
  Need(Finite(c.max_urange_m) && c.max_urange_m > 0, "max_urange_m must be > 0");
  Need(Finite(c.laser_pose_on_base.x) && Finite(c.laser_pose_on_base.y) && Finite(c.laser_pose_on_base.theta),
       "laser_pose_on_base must be finite");
  Need(Finite(c.odom_jump_m) && c.odom_jump_m > 0 && Finite(c.odom_jump_rad) && c.odom_jump_rad > 0,
       "odom_jump_m and odom_jump_rad must be > 0");
  Need(Finite(c.jump_sigma_xy_m) && c.jump_sigma_xy_m >= 0 && Finite(c.jump_sigma_theta_rad) &&
           c.jump_sigma_theta_rad >= 0 && Finite(c.missing_sigma_xy_m) && c.missing_sigma_xy_m >= 0 &&
           Finite(c.missing_sigma_theta_rad) && c.missing_sigma_theta_rad >= 0,
       "jump_sigma_* and missing_sigma_* must be >= 0");
}

RbpfConfig LoadRbpfConfig(config::MapReader& r, const RbpfConfig& defaults) {
  RbpfConfig c = defaults;
  auto positive = [&r](const std::string& key, double& v) {
    if (r.Optional(key, v)) r.Expect(v > 0, key, "a number > 0");
  };
  auto non_negative = [&r](config::MapReader& rr, const std::string& key, double& v) {
    if (rr.Optional(key, v)) rr.Expect(v >= 0, key, "a number >= 0");
  };
  if (r.Optional("particles", c.particles)) r.Expect(c.particles >= 1 && c.particles <= 10000, "particles", "a whole number in [1, 10000]");
  std::string proposal = ToString(c.proposal);
  if (r.Optional("proposal", proposal)) {
    if (proposal == "gaussian")
      c.proposal = Proposal::kGaussian;
    else if (proposal == "gmapping")
      c.proposal = Proposal::kGmapping;
    else
      r.Expect(false, "proposal", "one of gaussian, gmapping");
  }
  non_negative(r, "proposal_step_m", c.proposal_step_m);
  non_negative(r, "proposal_step_rad", c.proposal_step_rad);
  {
    config::MapReader g = r.Child("grid");
    if (g.Optional("resolution_m", c.grid.resolution_m))
      g.Expect(c.grid.resolution_m >= 1e-3 && c.grid.resolution_m <= 10, "resolution_m", "a number in [0.001, 10]");
    if (g.Optional("hit_logodds", c.grid.hit_logodds)) g.Expect(c.grid.hit_logodds > 0, "hit_logodds", "a number > 0");
    if (g.Optional("miss_logodds", c.grid.miss_logodds)) g.Expect(c.grid.miss_logodds < 0, "miss_logodds", "a number < 0");
    if (g.Optional("clamp_logodds", c.grid.clamp_logodds)) g.Expect(c.grid.clamp_logodds > 0, "clamp_logodds", "a number > 0");
    if (g.Optional("occupied_logodds", c.grid.occupied_logodds))
      g.Expect(std::abs(c.grid.occupied_logodds) < c.grid.clamp_logodds, "occupied_logodds",
               "a number strictly between -clamp_logodds and clamp_logodds");
    non_negative(g, "max_memory_mb", c.grid.max_memory_mb);
    if (g.Optional("max_extent_m", c.grid.max_extent_m)) g.Expect(c.grid.max_extent_m > 0, "max_extent_m", "a number > 0");
    g.Finish();
  }
  {
    config::MapReader m = r.Child("matcher");
    if (m.Optional("sigma", c.matcher.sigma)) m.Expect(c.matcher.sigma > 0, "sigma", "a number > 0");
    if (m.Optional("kernel_size", c.matcher.kernel_size))
      m.Expect(c.matcher.kernel_size >= 0 && c.matcher.kernel_size <= 10, "kernel_size", "a whole number in [0, 10]");
    if (m.Optional("lstep", c.matcher.lstep)) m.Expect(c.matcher.lstep > 0, "lstep", "a number > 0");
    if (m.Optional("astep", c.matcher.astep)) m.Expect(c.matcher.astep > 0, "astep", "a number > 0");
    if (m.Optional("iterations", c.matcher.iterations))
      m.Expect(c.matcher.iterations >= 0 && c.matcher.iterations <= 30, "iterations", "a whole number in [0, 30]");
    if (m.Optional("lsigma", c.matcher.lsigma)) m.Expect(c.matcher.lsigma > 0, "lsigma", "a number > 0");
    if (m.Optional("null_likelihood", c.matcher.null_likelihood))
      m.Expect(c.matcher.null_likelihood <= 0, "null_likelihood", "a number <= 0");
    m.Optional("free_check", c.matcher.free_check);
    if (m.Optional("coarse_levels", c.matcher.coarse_levels))
      m.Expect(c.matcher.coarse_levels >= 0 && c.matcher.coarse_levels <= 31, "coarse_levels", "a whole number in [0, 31]");
    non_negative(m, "coarse_point_spacing_m", c.matcher.coarse_point_spacing_m);
    m.Finish();
  }
  {
    config::MapReader n = r.Child("motion");
    non_negative(n, "srr", c.motion.srr);
    non_negative(n, "srt", c.motion.srt);
    non_negative(n, "str", c.motion.str);
    non_negative(n, "stt", c.motion.stt);
    n.Finish();
  }
  positive("ogain", c.ogain);
  if (r.Optional("lskip", c.lskip)) r.Expect(c.lskip >= 0 && c.lskip <= 1000, "lskip", "a whole number in [0, 1000]");
  non_negative(r, "match_point_spacing_m", c.match_point_spacing_m);
  r.Optional("minimum_score", c.minimum_score);
  non_negative(r, "motion_prior_weight", c.motion_prior_weight);
  non_negative(r, "linear_update_m", c.linear_update_m);
  non_negative(r, "angular_update_rad", c.angular_update_rad);
  if (r.Optional("temporal_update_s", c.temporal_update_s))
    r.Expect(std::isfinite(c.temporal_update_s), "temporal_update_s", "a number (< 0 = never)");
  if (r.Optional("resample_threshold", c.resample_threshold))
    r.Expect(c.resample_threshold >= 0 && c.resample_threshold <= 1, "resample_threshold", "a number in [0, 1]");
  positive("max_range_m", c.max_range_m);
  positive("max_urange_m", c.max_urange_m);
  std::vector<double> mount;
  if (r.Optional("laser_pose_on_base", mount)) {
    r.Expect(mount.size() == 3, "laser_pose_on_base", "a list [x, y, theta] of 3 numbers");
    c.laser_pose_on_base = Pose2{mount[0], mount[1], mount[2]};
  }
  positive("odom_jump_m", c.odom_jump_m);
  positive("odom_jump_rad", c.odom_jump_rad);
  non_negative(r, "jump_sigma_xy_m", c.jump_sigma_xy_m);
  non_negative(r, "jump_sigma_theta_rad", c.jump_sigma_theta_rad);
  non_negative(r, "missing_sigma_xy_m", c.missing_sigma_xy_m);
  non_negative(r, "missing_sigma_theta_rad", c.missing_sigma_theta_rad);
  if (r.Optional("threads", c.threads))
    r.Expect(c.threads >= 1 && c.threads <= 256, "threads", "a whole number in [1, 256]");
  r.Optional("seed", c.seed);
  r.Finish();
  CheckRbpfConfig(c);
  return c;
}

YAML::Node ToYaml(const RbpfConfig& c) {
  using config::NumberNode;
  YAML::Node n;
  n["particles"] = c.particles;
  n["proposal"] = ToString(c.proposal);
  n["proposal_step_m"] = NumberNode(c.proposal_step_m);
  n["proposal_step_rad"] = NumberNode(c.proposal_step_rad);
  YAML::Node g = n["grid"];
  g["resolution_m"] = NumberNode(c.grid.resolution_m);
  g["hit_logodds"] = NumberNode(c.grid.hit_logodds);
  g["miss_logodds"] = NumberNode(c.grid.miss_logodds);
  g["clamp_logodds"] = NumberNode(c.grid.clamp_logodds);
  g["occupied_logodds"] = NumberNode(c.grid.occupied_logodds);
  g["max_memory_mb"] = NumberNode(c.grid.max_memory_mb);
  g["max_extent_m"] = NumberNode(c.grid.max_extent_m);
  YAML::Node m = n["matcher"];
  m["sigma"] = NumberNode(c.matcher.sigma);
  m["kernel_size"] = c.matcher.kernel_size;
  m["lstep"] = NumberNode(c.matcher.lstep);
  m["astep"] = NumberNode(c.matcher.astep);
  m["iterations"] = c.matcher.iterations;
  m["lsigma"] = NumberNode(c.matcher.lsigma);
  m["null_likelihood"] = NumberNode(c.matcher.null_likelihood);
  m["free_check"] = c.matcher.free_check;
  m["coarse_levels"] = c.matcher.coarse_levels;
  m["coarse_point_spacing_m"] = NumberNode(c.matcher.coarse_point_spacing_m);
  YAML::Node noise = n["motion"];
  noise["srr"] = NumberNode(c.motion.srr);
  noise["srt"] = NumberNode(c.motion.srt);
  noise["str"] = NumberNode(c.motion.str);
  noise["stt"] = NumberNode(c.motion.stt);
  n["ogain"] = NumberNode(c.ogain);
  n["lskip"] = c.lskip;
  n["match_point_spacing_m"] = NumberNode(c.match_point_spacing_m);
  n["minimum_score"] = NumberNode(c.minimum_score);
  n["motion_prior_weight"] = NumberNode(c.motion_prior_weight);
  n["linear_update_m"] = NumberNode(c.linear_update_m);
  n["angular_update_rad"] = NumberNode(c.angular_update_rad);
  n["temporal_update_s"] = NumberNode(c.temporal_update_s);
  n["resample_threshold"] = NumberNode(c.resample_threshold);
  n["max_range_m"] = NumberNode(c.max_range_m);
  n["max_urange_m"] = NumberNode(c.max_urange_m);
  YAML::Node mount(YAML::NodeType::Sequence);
  for (const double v : {c.laser_pose_on_base.x, c.laser_pose_on_base.y, c.laser_pose_on_base.theta})
    mount.push_back(NumberNode(v));
  mount.SetStyle(YAML::EmitterStyle::Flow);
  n["laser_pose_on_base"] = mount;
  n["odom_jump_m"] = NumberNode(c.odom_jump_m);
  n["odom_jump_rad"] = NumberNode(c.odom_jump_rad);
  n["jump_sigma_xy_m"] = NumberNode(c.jump_sigma_xy_m);
  n["jump_sigma_theta_rad"] = NumberNode(c.jump_sigma_theta_rad);
  n["missing_sigma_xy_m"] = NumberNode(c.missing_sigma_xy_m);
  n["missing_sigma_theta_rad"] = NumberNode(c.missing_sigma_theta_rad);
  n["threads"] = c.threads;
  n["seed"] = c.seed;
  return n;
}

}  // namespace mwf::slam::rbpf
