// worlds/params/defaults.yaml is generated from the modules' ToYaml (bench/run/module_defaults.hpp);
// these tests fail when it is out of date and say how to regenerate it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "bench/run/module_defaults.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/filter/people_filter.hpp"
#include "core/follow/follower_config.hpp"
#include "core/perception/perception_config.hpp"
#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/rbpf/rbpf_config.hpp"
#include "core/tracking/tracker_config.hpp"

namespace mwf::run {
namespace {

const std::string kPath = std::string(MWF_SOURCE_DIR) + "/worlds/params/defaults.yaml";

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first line where a and b differ (1-based), with both versions of it.
std::string FirstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ha = static_cast<bool>(std::getline(sa, la)), hb = static_cast<bool>(std::getline(sb, lb));
    if (!ha && !hb) return "none";
    if (!ha || !hb || la != lb)
      return "line " + std::to_string(line) + ": file '" + (ha ? la : "<end>") + "', code '" + (hb ? lb : "<end>") + "'";
  }
}

TEST(DefaultsFile, IsWhatTheCodeWrites) {
  const std::string file = ReadText(kPath), code = ModuleDefaultsText();
  EXPECT_TRUE(file == code) << kPath << " differs from the modules' defaults (first difference at "
                            << FirstDifference(file, code) << "); regenerate it from the source folder with\n  "
                            << kRegenerateDefaultsCommand;
}

// Each section loads through its module's loader to the default config (the text reads back exactly).
TEST(DefaultsFile, SectionsLoadToTheDefaults) {
  const config::Document d = config::LoadString(ModuleDefaultsText(), "defaults.yaml");
  config::MapReader root(d.root, d.file);
  config::MapReader perception = root.Child("perception");
  EXPECT_TRUE(perception::LoadPerceptionConfig(perception) == perception::PerceptionConfig{});
  config::MapReader tracker = root.Child("tracker");
  EXPECT_TRUE(tracking::LoadTrackerConfig(tracker) == tracking::TrackerConfig{});
  config::MapReader filt = root.Child("filter");
  EXPECT_TRUE(filter::LoadFilterConfig(filt) == filter::FilterConfig{});
  config::MapReader follow = root.Child("follow");
  follow::FollowerConfig f;
  follow::LoadFollowerConfig(follow, f);
  EXPECT_TRUE(f == follow::FollowerConfig{});
  config::MapReader rbpf = root.Child("rbpf");
  EXPECT_TRUE(slam::rbpf::LoadRbpfConfig(rbpf) == slam::rbpf::RbpfConfig{});
  config::MapReader graph = root.Child("graph");
  EXPECT_TRUE(slam::graph::LoadGraphSlamConfig(graph) == slam::graph::GraphSlamConfig{});
  root.Finish();
}

}  // namespace
}  // namespace mwf::run
