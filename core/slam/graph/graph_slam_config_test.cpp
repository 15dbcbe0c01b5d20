#include "core/slam/graph/graph_slam_config.hpp"

#include <gtest/gtest.h>

namespace mwf::slam::graph {
namespace {

GraphSlamConfig Load(const std::string& text) {
  const config::Document d = config::LoadString(text, "graph.yaml");
  config::MapReader r(d.root, d.file);
  return LoadGraphSlamConfig(r);
}

std::string ErrorOf(const std::string& text) {
  try {
    Load(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GraphSlamConfig, DefaultsAndOverrides) {
  const GraphSlamConfig d = Load("{}");
  EXPECT_EQ(d.map_resolution_m, 0.02);
  EXPECT_EQ(d.submaps.num_range_data, 90);
  EXPECT_EQ(d.submaps.hit_probability, 0.55);
  EXPECT_EQ(d.submaps.miss_probability, 0.49);
  const GraphSlamConfig c = Load(
      "laser_in_base: [0.1, 0.0, 0.0]\nsubmaps:\n  num_range_data: 30\nloop_closure:\n  min_score: 0.6\n"
      "map_resolution_m: 0.05\n");
  EXPECT_EQ(c.laser_in_base.x, 0.1);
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

}  // namespace
}  // namespace mwf::slam::graph
