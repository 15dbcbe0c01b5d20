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
  using config::AtLeast;
  using config::Greater;
  using config::InRange;
  RbpfConfig c = defaults;
  r.Read("particles", &c.particles, InRange(1, 10000));
  std::string proposal = ToString(c.proposal);
  if (r.Read("proposal", &proposal)) {
    if (proposal == "gaussian")
      c.proposal = Proposal::kGaussian;
    else if (proposal == "gmapping")
      c.proposal = Proposal::kGmapping;
    else
      r.Expect(false, "proposal", "one of gaussian, gmapping");
  }
  r.Read("proposal_step_m", &c.proposal_step_m, AtLeast(0.0));
  r.Read("proposal_step_rad", &c.proposal_step_rad, AtLeast(0.0));
  {
    config::MapReader g = r.Child("grid");
    g.Read("resolution_m", &c.grid.resolution_m, InRange(1e-3, 10.0));
    g.Read("hit_logodds", &c.grid.hit_logodds, Greater(0.0));
    g.Read("miss_logodds", &c.grid.miss_logodds, config::Below(0.0));
    g.Read("clamp_logodds", &c.grid.clamp_logodds, Greater(0.0));
    g.Read("occupied_logodds", &c.grid.occupied_logodds, Greater(-c.grid.clamp_logodds).Below(c.grid.clamp_logodds));
    g.Read("max_memory_mb", &c.grid.max_memory_mb, AtLeast(0.0));
    g.Read("max_extent_m", &c.grid.max_extent_m, Greater(0.0));
    g.Finish();
  }
  {
    config::MapReader m = r.Child("matcher");
    m.Read("sigma", &c.matcher.sigma, Greater(0.0));
    m.Read("kernel_size", &c.matcher.kernel_size, InRange(0, 10));
    m.Read("lstep", &c.matcher.lstep, Greater(0.0));
    m.Read("astep", &c.matcher.astep, Greater(0.0));
    m.Read("iterations", &c.matcher.iterations, InRange(0, 30));
    m.Read("lsigma", &c.matcher.lsigma, Greater(0.0));
    m.Read("null_likelihood", &c.matcher.null_likelihood, config::AtMost(0.0));
    m.Read("free_check", &c.matcher.free_check);
    m.Read("coarse_levels", &c.matcher.coarse_levels, InRange(0, 31));
    m.Read("coarse_point_spacing_m", &c.matcher.coarse_point_spacing_m, AtLeast(0.0));
    m.Finish();
  }
  {
    config::MapReader n = r.Child("motion");
    n.Read("srr", &c.motion.srr, AtLeast(0.0));
    n.Read("srt", &c.motion.srt, AtLeast(0.0));
    n.Read("str", &c.motion.str, AtLeast(0.0));
    n.Read("stt", &c.motion.stt, AtLeast(0.0));
    n.Finish();
  }
  r.Read("ogain", &c.ogain, Greater(0.0));
  r.Read("lskip", &c.lskip, InRange(0, 1000));
  r.Read("match_point_spacing_m", &c.match_point_spacing_m, AtLeast(0.0));
  r.Read("minimum_score", &c.minimum_score);
  r.Read("motion_prior_weight", &c.motion_prior_weight, AtLeast(0.0));
  r.Read("linear_update_m", &c.linear_update_m, AtLeast(0.0));
  r.Read("angular_update_rad", &c.angular_update_rad, AtLeast(0.0));
  r.Read("temporal_update_s", &c.temporal_update_s);  // < 0 = never
  r.Read("resample_threshold", &c.resample_threshold, InRange(0.0, 1.0));
  r.Read("max_range_m", &c.max_range_m, Greater(0.0));
  r.Read("max_urange_m", &c.max_urange_m, Greater(0.0));
  std::vector<double> mount;
  if (r.Read("laser_pose_on_base", &mount)) {
    r.Expect(mount.size() == 3, "laser_pose_on_base", "a list [x, y, theta] of 3 numbers");
    c.laser_pose_on_base = Pose2{mount[0], mount[1], mount[2]};
  }
  r.Read("odom_jump_m", &c.odom_jump_m, Greater(0.0));
  r.Read("odom_jump_rad", &c.odom_jump_rad, Greater(0.0));
  r.Read("jump_sigma_xy_m", &c.jump_sigma_xy_m, AtLeast(0.0));
  r.Read("jump_sigma_theta_rad", &c.jump_sigma_theta_rad, AtLeast(0.0));
  r.Read("missing_sigma_xy_m", &c.missing_sigma_xy_m, AtLeast(0.0));
  r.Read("missing_sigma_theta_rad", &c.missing_sigma_theta_rad, AtLeast(0.0));
  r.Read("threads", &c.threads, InRange(1, 256));
  r.Read("seed", &c.seed);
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
