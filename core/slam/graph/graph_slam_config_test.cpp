#include "core/config/testing/error_of.hpp"
#include "core/slam/graph/graph_slam_config.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/config/testing/round_trip.hpp"
#include "core/slam/graph/graph_slam.hpp"

namespace mwf::slam::graph {
namespace {

GraphSlamConfig Load(const std::string& text) {
  const config::Document d = config::LoadString(text, "graph.yaml");
  config::MapReader r(d.root, d.file);
  return LoadGraphSlamConfig(r);
}

std::string ErrorOf(const std::string& text) {
  return config::testing::ErrorOf<config::ConfigError>([&] { Load(text); });
}

TEST(GraphSlamConfig, DefaultsAndOverrides) {
  const GraphSlamConfig d = Load("{}");
  EXPECT_EQ(d.map_resolution_m, 0.02);
  EXPECT_EQ(d.submaps.num_range_data, 90);
  EXPECT_EQ(d.submaps.hit_probability, 0.55);
  EXPECT_EQ(d.submaps.miss_probability, 0.49);
  const GraphSlamConfig c = Load(
      "submaps:\n  num_range_data: 30\nloop_closure:\n  min_score: 0.6\n"
      "map_resolution_m: 0.05\n");
  EXPECT_EQ(c.submaps.num_range_data, 30);
  EXPECT_EQ(c.loop_closure.min_score, 0.6);
  EXPECT_EQ(c.map_resolution_m, 0.05);
}

TEST(GraphSlamConfig, BadValuesNameTheKey) {
  EXPECT_NE(ErrorOf("submaps:\n  hit_probability: 0.4\n").find("submaps.hit_probability"), std::string::npos);
  EXPECT_NE(ErrorOf("submaps:\n  typo: 1\n").find("typo"), std::string::npos);
  EXPECT_NE(ErrorOf("laser_in_base: [1, 2]\n").find("laser_in_base"), std::string::npos);
  EXPECT_NE(ErrorOf("preprocess:\n  min_range_m: 5\n  max_range_m: 1\n").find("max_range_m"), std::string::npos);
  EXPECT_NE(ErrorOf("submaps:\n  resolution_m: 0.1\n  coarse_resolution_m: 0.05\n").find("coarse_resolution_m"),
            std::string::npos);
}

// The message of ValidateGraphSlamConfig(c) ("" when it passes).
std::string ValidationErrorOf(const GraphSlamConfig& c) {
  try {
    ValidateGraphSlamConfig(c);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GraphSlamConfig, FinalConfigIsValidatedNamingTheKey) {
  // Values set after loading (the command line's --laser-pose and --resolution) are checked by the
  // same function as the file's; the message names the key and the value.
  EXPECT_EQ(ValidationErrorOf(GraphSlamConfig{}), "");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  GraphSlamConfig c;
  c.laser_in_base = {nan, 0, 0};
  EXPECT_NE(ValidationErrorOf(c).find("laser_in_base = [nan, 0, 0], expected three finite numbers"), std::string::npos)
      << ValidationErrorOf(c);
  c.laser_in_base = {0, 0, inf};
  EXPECT_NE(ValidationErrorOf(c).find("laser_in_base"), std::string::npos);
  EXPECT_THROW({ GraphSlam slam(c); }, config::ConfigError);
  c = GraphSlamConfig{};
  c.submaps.resolution_m = 1e-6;
  EXPECT_NE(ValidationErrorOf(c).find("submaps.resolution_m = 1e-06, expected a value in [0.001, 1]"),
            std::string::npos)
      << ValidationErrorOf(c);
  c = GraphSlamConfig{};
  c.map_resolution_m = 1e300;
  EXPECT_NE(ValidationErrorOf(c).find("map_resolution_m = 1e+300"), std::string::npos) << ValidationErrorOf(c);
  c = GraphSlamConfig{};
  c.submaps.coarse_resolution_m = 1e300;
  EXPECT_NE(ValidationErrorOf(c).find("submaps.coarse_resolution_m"), std::string::npos);
  c = GraphSlamConfig{};
  c.odom_jump_m = nan;
  EXPECT_NE(ValidationErrorOf(c).find("odom_jump_m = nan"), std::string::npos) << ValidationErrorOf(c);
  c = GraphSlamConfig{};
  c.submaps.max_grid_memory_mb = 0;
  EXPECT_NE(ValidationErrorOf(c).find("submaps.max_grid_memory_mb"), std::string::npos);
  c = GraphSlamConfig{};
  c.submaps.max_total_memory_mb = nan;
  EXPECT_NE(ValidationErrorOf(c).find("submaps.max_total_memory_mb"), std::string::npos) << ValidationErrorOf(c);
}

TEST(GraphSlamConfig, OdometryJumpAndGridBoundKeys) {
  const GraphSlamConfig d = Load("{}");
  EXPECT_EQ(d.odom_jump_m, 3.0);
  EXPECT_EQ(d.odom_jump_rad, 2.0);
  EXPECT_EQ(d.submaps.max_extent_m, 2000.0);
  EXPECT_EQ(d.submaps.max_grid_memory_mb, 512.0);
  EXPECT_EQ(d.submaps.max_total_memory_mb, 4096.0);
  const GraphSlamConfig c = Load(
      "odom_jump_m: 1.5\nodom_jump_rad: 0.5\nsubmaps:\n  max_extent_m: 300\n  max_grid_memory_mb: 64\n"
      "  max_total_memory_mb: 256\n");
  EXPECT_EQ(c.odom_jump_m, 1.5);
  EXPECT_EQ(c.odom_jump_rad, 0.5);
  EXPECT_EQ(c.submaps.max_extent_m, 300.0);
  EXPECT_EQ(c.submaps.max_grid_memory_mb, 64.0);
  EXPECT_EQ(c.submaps.max_total_memory_mb, 256.0);
  EXPECT_NE(ErrorOf("odom_jump_m: 0\n").find("odom_jump_m"), std::string::npos);
  EXPECT_NE(ErrorOf("odom_jump_rad: .nan\n").find("odom_jump_rad"), std::string::npos);
  EXPECT_NE(ErrorOf("submaps:\n  max_extent_m: -1\n").find("submaps.max_extent_m"), std::string::npos);
  EXPECT_NE(ErrorOf("submaps:\n  max_grid_memory_mb: 0\n").find("submaps.max_grid_memory_mb"), std::string::npos);
  EXPECT_NE(ErrorOf("submaps:\n  max_total_memory_mb: 0.5\n").find("submaps.max_total_memory_mb"), std::string::npos);
  EXPECT_NE(ErrorOf("laser_in_base: [.nan, 0, 0]\n").find("laser_in_base"), std::string::npos);
}

// ToYaml writes every key the loader reads (and no other: the loader rejects unknown keys).
TEST(GraphSlamConfig, WritesTheKeysItReads) {
  GraphSlamConfig changed;
  changed.preprocess.adaptive_min_num_points = 150;
  changed.motion_filter.max_angle_rad = 0.02;
  changed.submaps.resolution_m = 0.05;
  changed.submaps.coarse_resolution_m = 0.1;
  changed.real_time_matcher.enabled = false;
  changed.ceres_matcher.max_num_iterations = 10;
  changed.loop_closure.global_search_every_n_nodes = 0;
  changed.optimization.huber_scale = 0.5;
  changed.match_interval_s = 0.0;
  for (const GraphSlamConfig& c : {GraphSlamConfig{}, changed}) {
    const YAML::Node n = ToYaml(c);
    EXPECT_TRUE(config::testing::ReloadAsText(n, LoadGraphSlamConfig) == c) << YAML::Dump(n);
  }
}

}  // namespace
}  // namespace mwf::slam::graph
