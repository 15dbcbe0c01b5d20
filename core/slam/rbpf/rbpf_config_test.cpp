#include "core/config/testing/error_of.hpp"
#include "core/slam/rbpf/rbpf_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>
#include "core/config/testing/round_trip.hpp"

namespace mwf::slam::rbpf {
namespace {

RbpfConfig Load(const std::string& text) {
  const config::Document d = config::LoadString(text, "rbpf.yaml");
  config::MapReader r(d.root, d.file);
  return LoadRbpfConfig(r);
}

TEST(RbpfConfig, DefaultsAreGMappings) {
  const RbpfConfig c;
  EXPECT_EQ(c.particles, 30);
  EXPECT_DOUBLE_EQ(c.grid.resolution_m, 0.02);
  EXPECT_DOUBLE_EQ(c.matcher.sigma, 0.05);
  EXPECT_EQ(c.matcher.kernel_size, 1);
  EXPECT_DOUBLE_EQ(c.matcher.lstep, 0.05);
  EXPECT_DOUBLE_EQ(c.matcher.astep, 0.05);
  EXPECT_EQ(c.matcher.iterations, 5);
  EXPECT_DOUBLE_EQ(c.matcher.lsigma, 0.075);
  EXPECT_DOUBLE_EQ(c.ogain, 3.0);
  EXPECT_EQ(c.lskip, 0);
  EXPECT_DOUBLE_EQ(c.match_point_spacing_m, 0.0);  // every beam, as GMapping
  EXPECT_EQ(c.threads, 1);
  EXPECT_DOUBLE_EQ(c.motion.srr, 0.1);
  EXPECT_DOUBLE_EQ(c.motion.srt, 0.2);
  EXPECT_DOUBLE_EQ(c.motion.str, 0.1);
  EXPECT_DOUBLE_EQ(c.motion.stt, 0.2);
  EXPECT_DOUBLE_EQ(c.linear_update_m, 1.0);
  EXPECT_DOUBLE_EQ(c.angular_update_rad, 0.5);
  EXPECT_LT(c.temporal_update_s, 0.0);  // off, as GMapping's temporalUpdate -1
  EXPECT_DOUBLE_EQ(c.resample_threshold, 0.5);
  // Not GMapping's code but its paper's proposal (§IV); proposal: gmapping selects the code's.
  EXPECT_EQ(c.proposal, Proposal::kGaussian);
  EXPECT_DOUBLE_EQ(c.proposal_step_m, 0.0);
  EXPECT_DOUBLE_EQ(c.motion_prior_weight, 0.0);  // GMapping's climb: the score alone
  EXPECT_NO_THROW(CheckRbpfConfig(c));
}

TEST(RbpfConfig, ReadsNestedKeys) {
  const RbpfConfig c = Load(
      "particles: 12\ngrid: {resolution_m: 0.05, max_memory_mb: 64}\nmatcher: {sigma: 0.1, iterations: 3, coarse_levels: 2, coarse_point_spacing_m: 0.2}\n"
      "motion: {srr: 0.05}\nlinear_update_m: 0.5\nseed: 9\n"
      "match_point_spacing_m: 0.04\nthreads: 4\nproposal: gmapping\nproposal_step_m: 0.01\n"
      "temporal_update_s: 0.5\nmotion_prior_weight: 5\n");
  EXPECT_DOUBLE_EQ(c.temporal_update_s, 0.5);
  EXPECT_DOUBLE_EQ(c.motion_prior_weight, 5.0);
  EXPECT_EQ(c.proposal, Proposal::kGmapping);
  EXPECT_DOUBLE_EQ(c.proposal_step_m, 0.01);
  EXPECT_EQ(c.threads, 4);
  EXPECT_DOUBLE_EQ(c.match_point_spacing_m, 0.04);
  EXPECT_EQ(c.particles, 12);
  EXPECT_DOUBLE_EQ(c.grid.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(c.grid.max_memory_mb, 64);
  EXPECT_DOUBLE_EQ(c.matcher.sigma, 0.1);
  EXPECT_EQ(c.matcher.iterations, 3);
  EXPECT_EQ(c.matcher.coarse_levels, 2);
  EXPECT_DOUBLE_EQ(c.matcher.coarse_point_spacing_m, 0.2);
  EXPECT_DOUBLE_EQ(c.motion.srr, 0.05);
  EXPECT_DOUBLE_EQ(c.motion.stt, 0.2);
  EXPECT_DOUBLE_EQ(c.linear_update_m, 0.5);
  EXPECT_EQ(c.seed, 9u);
}

// The message of the ConfigError that loading `text` throws ("" when it loads).
std::string ErrorOf(const std::string& text) {
  return config::testing::ErrorOf<config::ConfigError>([&] { Load(text); });
}

TEST(RbpfConfig, ErrorsNameFileLineAndKey) {
  const std::string sigma = ErrorOf("particles: 30\nmatcher:\n  sigma: -1\n");
  EXPECT_NE(sigma.find("rbpf.yaml:3:10: key 'matcher.sigma'"), std::string::npos) << sigma;
  const std::string unknown = ErrorOf("partcles: 30\n");
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  // The mount is the run's (the source's, or --laser-pose), not a back-end key.
  EXPECT_THROW(Load("laser_in_base: [0.2, 0, 0]\n"), config::ConfigError);
  EXPECT_THROW(Load("particles: 0\n"), config::ConfigError);
  EXPECT_THROW(Load("grid: {resolution_m: abc}\n"), config::ConfigError);
  EXPECT_THROW(Load("match_point_spacing_m: -0.01\n"), config::ConfigError);
  EXPECT_THROW(Load("threads: 0\n"), config::ConfigError);
  EXPECT_THROW(Load("matcher: {coarse_levels: -1}\n"), config::ConfigError);
  EXPECT_THROW(Load("matcher: {coarse_point_spacing_m: -0.1}\n"), config::ConfigError);
  const std::string proposal = ErrorOf("proposal: gauss\n");
  EXPECT_NE(proposal.find("one of gaussian, gmapping"), std::string::npos) << proposal;
  EXPECT_THROW(Load("proposal_step_rad: -1\n"), config::ConfigError);
  const std::string prior = ErrorOf("motion_prior_weight: -2\n");
  EXPECT_NE(prior.find("key 'motion_prior_weight'"), std::string::npos) << prior;
  RbpfConfig bad;
  bad.motion_prior_weight = std::nan("");
  EXPECT_THROW(CheckRbpfConfig(bad), std::invalid_argument);
  EXPECT_THROW(Load("grid: {occupied_logodds: 6}\n"), config::ConfigError);
}

// One statement of the limits: the loader reports CheckRbpfConfig's first failing limit at its key,
// the checks name nested keys by their YAML path, and the scan matcher's constructor applies the
// same matcher limits.
TEST(RbpfConfig, LoaderAndConstructorShareTheLimits) {
  const std::string sigma = ErrorOf("matcher:\n  lsigma: 0\n");
  EXPECT_NE(sigma.find("rbpf.yaml:2:11: key 'matcher.lsigma': expected a finite number > 0, got '0'"),
            std::string::npos)
      << sigma;
  const std::string occupied = ErrorOf("grid: {clamp_logodds: 2, occupied_logodds: 3}\n");
  EXPECT_NE(occupied.find("key 'grid.occupied_logodds'"), std::string::npos) << occupied;
  const std::string threads = ErrorOf("threads: 300\n");
  EXPECT_NE(threads.find("key 'threads': expected a whole number in [1, 256], got '300'"), std::string::npos) << threads;
  std::vector<std::string> keys;
  CheckRbpfConfig(RbpfConfig{}, [&keys](bool ok, const std::string& key, const std::string&) {
    EXPECT_TRUE(ok) << key;
    keys.push_back(key);
  });
  for (const char* k : {"particles", "grid.resolution_m", "matcher.sigma", "motion.srr", "threads"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  RbpfConfig bad;
  bad.matcher.null_likelihood = 0.5;
  try {
    CheckRbpfConfig(bad);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "rbpf config: matcher.null_likelihood: expected a finite number <= 0");
  }
  EXPECT_THROW(ScanMatcher{bad.matcher}, std::invalid_argument);
}

// ToYaml writes every key the loader reads (and no other: the loader rejects unknown keys).
TEST(RbpfConfig, WritesTheKeysItReads) {
  RbpfConfig changed;
  changed.particles = 12;
  changed.proposal = Proposal::kGmapping;
  changed.grid.resolution_m = 0.05;
  changed.grid.miss_logodds = -0.4f;
  changed.matcher.free_check = false;
  changed.matcher.coarse_levels = 2;
  changed.motion.stt = 0.05;
  changed.temporal_update_s = 2.5;
  changed.threads = 2;
  changed.seed = 18446744073709551615u;
  for (const RbpfConfig& c : {RbpfConfig{}, changed}) {
    const YAML::Node n = ToYaml(c);
    const RbpfConfig back = config::testing::ReloadAsText(n, [](config::MapReader& r) { return LoadRbpfConfig(r); });
    EXPECT_TRUE(back == c) << YAML::Dump(n);
  }
}

}  // namespace
}  // namespace mwf::slam::rbpf
