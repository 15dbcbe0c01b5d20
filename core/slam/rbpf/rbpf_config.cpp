#include "core/slam/rbpf/rbpf_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mwf::slam::rbpf {
namespace {

bool Finite(double v) { return std::isfinite(v); }

// `check` for the fields of a nested config: keys prefixed with "prefix.".
grid::LimitCheck Nested(const grid::LimitCheck& check, const std::string& prefix) {
  return [&check, prefix](bool ok, const std::string& key, const std::string& expected) {
    check(ok, prefix + "." + key, expected);
  };
}

}  // namespace

const char* ToString(Proposal p) { return p == Proposal::kGaussian ? "gaussian" : "gmapping"; }

void CheckRbpfConfig(const RbpfConfig& c, const grid::LimitCheck& check) {
  auto non_negative = [&check](double v, const char* key) { check(Finite(v) && v >= 0, key, "a finite number >= 0"); };
  auto positive = [&check](double v, const char* key) { check(Finite(v) && v > 0, key, "a finite number > 0"); };
  check(c.particles >= 1 && c.particles <= 10000, "particles", "a whole number in [1, 10000]");
  check(c.proposal == Proposal::kGaussian || c.proposal == Proposal::kGmapping, "proposal",
        "one of gaussian, gmapping");
  non_negative(c.proposal_step_m, "proposal_step_m");
  non_negative(c.proposal_step_rad, "proposal_step_rad");
  grid::CheckGridConfig(c.grid, Nested(check, "grid"));
  CheckMatcherConfig(c.matcher, Nested(check, "matcher"));
  non_negative(c.motion.srr, "motion.srr");
  non_negative(c.motion.srt, "motion.srt");
  non_negative(c.motion.str, "motion.str");
  non_negative(c.motion.stt, "motion.stt");
  positive(c.ogain, "ogain");
  check(c.lskip >= 0 && c.lskip <= 1000, "lskip", "a whole number in [0, 1000]");
  non_negative(c.match_point_spacing_m, "match_point_spacing_m");
  check(Finite(c.minimum_score), "minimum_score", "a finite number");
  non_negative(c.motion_prior_weight, "motion_prior_weight");
  non_negative(c.linear_update_m, "linear_update_m");
  non_negative(c.angular_update_rad, "angular_update_rad");
  check(Finite(c.temporal_update_s), "temporal_update_s", "a finite number (< 0 = never)");
  check(Finite(c.resample_threshold) && c.resample_threshold >= 0 && c.resample_threshold <= 1, "resample_threshold",
        "a number in [0, 1]");
  positive(c.max_range_m, "max_range_m");
  positive(c.max_urange_m, "max_urange_m");
  check(Finite(c.laser_in_base.x) && Finite(c.laser_in_base.y) && Finite(c.laser_in_base.theta),
        "laser_in_base", "a list [x, y, theta] of 3 finite numbers");
  positive(c.odom_jump_m, "odom_jump_m");
  positive(c.odom_jump_rad, "odom_jump_rad");
  non_negative(c.jump_sigma_xy_m, "jump_sigma_xy_m");
  non_negative(c.jump_sigma_theta_rad, "jump_sigma_theta_rad");
  non_negative(c.missing_sigma_xy_m, "missing_sigma_xy_m");
  non_negative(c.missing_sigma_theta_rad, "missing_sigma_theta_rad");
  check(c.threads >= 1 && c.threads <= 256, "threads", "a whole number in [1, 256]");
}

void CheckRbpfConfig(const RbpfConfig& c) {
  CheckRbpfConfig(c, [](bool ok, const std::string& key, const std::string& expected) {
    if (!ok) throw std::invalid_argument("rbpf config: " + key + ": expected " + expected);
  });
}

RbpfConfig LoadRbpfConfig(config::MapReader& r, const RbpfConfig& defaults) {
  RbpfConfig c = defaults;
  r.Optional("particles", c.particles);
  std::string proposal = ToString(c.proposal);
  if (r.Read("proposal", &proposal)) {
    if (proposal == "gaussian")
      c.proposal = Proposal::kGaussian;
    else if (proposal == "gmapping")
      c.proposal = Proposal::kGmapping;
    else
      r.Expect(false, "proposal", "one of gaussian, gmapping");
  }
  r.Optional("proposal_step_m", c.proposal_step_m);
  r.Optional("proposal_step_rad", c.proposal_step_rad);
  config::MapReader g = r.Child("grid");
  g.Optional("resolution_m", c.grid.resolution_m);
  g.Optional("hit_logodds", c.grid.hit_logodds);
  g.Optional("miss_logodds", c.grid.miss_logodds);
  g.Optional("clamp_logodds", c.grid.clamp_logodds);
  g.Optional("occupied_logodds", c.grid.occupied_logodds);
  g.Optional("max_memory_mb", c.grid.max_memory_mb);
  g.Optional("max_extent_m", c.grid.max_extent_m);
  g.Finish();
  config::MapReader m = r.Child("matcher");
  m.Optional("sigma", c.matcher.sigma);
  m.Optional("kernel_size", c.matcher.kernel_size);
  m.Optional("lstep", c.matcher.lstep);
  m.Optional("astep", c.matcher.astep);
  m.Optional("iterations", c.matcher.iterations);
  m.Optional("lsigma", c.matcher.lsigma);
  m.Optional("null_likelihood", c.matcher.null_likelihood);
  m.Optional("free_check", c.matcher.free_check);
  m.Optional("coarse_levels", c.matcher.coarse_levels);
  m.Optional("coarse_point_spacing_m", c.matcher.coarse_point_spacing_m);
  m.Finish();
  config::MapReader n = r.Child("motion");
  n.Optional("srr", c.motion.srr);
  n.Optional("srt", c.motion.srt);
  n.Optional("str", c.motion.str);
  n.Optional("stt", c.motion.stt);
  n.Finish();
  r.Optional("ogain", c.ogain);
  r.Optional("lskip", c.lskip);
  r.Optional("match_point_spacing_m", c.match_point_spacing_m);
  r.Optional("minimum_score", c.minimum_score);
  r.Optional("motion_prior_weight", c.motion_prior_weight);
  r.Optional("linear_update_m", c.linear_update_m);
  r.Optional("angular_update_rad", c.angular_update_rad);
  r.Optional("temporal_update_s", c.temporal_update_s);
  r.Optional("resample_threshold", c.resample_threshold);
  r.Optional("max_range_m", c.max_range_m);
  r.Optional("max_urange_m", c.max_urange_m);
  r.Optional("odom_jump_m", c.odom_jump_m);
  r.Optional("odom_jump_rad", c.odom_jump_rad);
  r.Optional("jump_sigma_xy_m", c.jump_sigma_xy_m);
  r.Optional("jump_sigma_theta_rad", c.jump_sigma_theta_rad);
  r.Optional("missing_sigma_xy_m", c.missing_sigma_xy_m);
  r.Optional("missing_sigma_theta_rad", c.missing_sigma_theta_rad);
  r.Optional("threads", c.threads);
  r.Optional("seed", c.seed);
  r.Finish();
  // The limits: CheckRbpfConfig's, reported at the offending key of the file (or of the mapping
  // that holds it when the file does not set the key).
  CheckRbpfConfig(c, [&](bool ok, const std::string& key, const std::string& expected) {
    if (ok) return;
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) return r.Expect(false, key, expected);
    const std::string section = key.substr(0, dot), field = key.substr(dot + 1);
    (section == "grid" ? g : section == "matcher" ? m : n).Expect(false, field, expected);
  });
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
