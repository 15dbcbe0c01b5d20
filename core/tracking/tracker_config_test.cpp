#include "core/tracking/tracker_config.hpp"

#include <gtest/gtest.h>

#include "core/config/testing/round_trip.hpp"

namespace mwf::tracking {
namespace {

TrackerConfig Load(const std::string& text) {
  const config::Document d = config::LoadString(text, "tracker.yaml");
  config::MapReader r(d.root, d.file);
  return LoadTrackerConfig(r);
}

TEST(TrackerConfig, DefaultsAreTableII) {
  const TrackerConfig c;
  EXPECT_EQ(c.delta_m, 0.5);
  EXPECT_EQ(c.epsilon, 0.9);
  EXPECT_EQ(c.c_min, 0.1);
  EXPECT_EQ(c.kalman.q, 0.05);
  EXPECT_EQ(c.kalman.r, 0.1);
  EXPECT_EQ(c.kalman.p0, 0.05);
}

TEST(TrackerConfig, ReadsKeysAndKeepsDefaults) {
  const TrackerConfig c = Load("delta_m: 0.7\nq: 0.02\nreference_period_s: 0.1\ngrid:\n  resolution_m: 0.05\n");
  EXPECT_EQ(c.delta_m, 0.7);
  EXPECT_EQ(c.kalman.q, 0.02);
  EXPECT_EQ(c.kalman.reference_period_s, 0.1);
  EXPECT_EQ(c.grid.resolution_m, 0.05);
  EXPECT_EQ(c.epsilon, 0.9);
}

TEST(TrackerConfig, RejectsBadValuesAndUnknownKeys) {
  try {
    Load("epsilon: -1\n");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Load("c_min: 1.5\n"), config::ConfigError);
  EXPECT_THROW(Load("gate: 0.3\n"), config::ConfigError);
  EXPECT_THROW(Load("grid: {size: 3}\n"), config::ConfigError);
  EXPECT_THROW(Load("motion: walk\n"), config::ConfigError);
  EXPECT_THROW(Load("motion_dead_band_m: 0.6\n"), config::ConfigError);  // not below δ
  EXPECT_THROW(Load("single_leg_min_confidence: 2\n"), config::ConfigError);
  EXPECT_THROW(Load("gate_speed_mps: -1\n"), config::ConfigError);
  EXPECT_THROW(Load("weak_detections_continue: maybe\n"), config::ConfigError);
}

TEST(TrackerConfig, ReadsTheInitiationRules) {
  const TrackerConfig c = Load("motion: displacement\nmotion_dead_band_m: 0.02\nweak_detections_continue: false\n"
                               "single_leg_min_confidence: 0\ngate_m: 0.4\ngate_speed_mps: 0\n");
  EXPECT_EQ(c.motion, InitiationMotion::kDisplacement);
  EXPECT_EQ(c.motion_dead_band_m, 0.02);
  EXPECT_FALSE(c.weak_detections_continue);
  EXPECT_EQ(c.single_leg_min_confidence, 0.0);
  EXPECT_EQ(c.gate_m, 0.4);
  EXPECT_EQ(c.gate_speed_mps, 0.0);
  EXPECT_EQ(Load("{}").motion, InitiationMotion::kPathLength);
  // The dead band matters only for path_length: a small δ is fine with displacement.
  EXPECT_EQ(Load("motion: displacement\ndelta_m: 0.08\n").delta_m, 0.08);
  EXPECT_THROW(Load("delta_m: 0.08\n"), config::ConfigError);  // below the 0.1 m dead band
}

// ToYaml writes every key the loader reads (and no other: the loader rejects unknown keys).
TEST(TrackerConfig, WritesTheKeysItReads) {
  TrackerConfig changed;
  changed.kalman.q = 0.07;
  changed.kalman.reference_period_s = 0.1;
  changed.delta_m = 0.3;
  changed.motion = InitiationMotion::kDisplacement;
  changed.weak_detections_continue = false;
  changed.c_min = 0.2;
  changed.gate_m = 1.0 / 3.0;
  changed.expected_min_pair_s = 0.0;
  changed.grid.radius_m = 12.5;
  for (const TrackerConfig& c : {TrackerConfig{}, changed}) {
    const YAML::Node n = ToYaml(c);
    EXPECT_TRUE(config::testing::ReloadAsText(n, LoadTrackerConfig) == c) << YAML::Dump(n);
  }
}

}  // namespace
}  // namespace mwf::tracking
