#include "core/perception/leg_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <limits>

#include "core/config/testing/round_trip.hpp"
#include "core/perception/leg_training.hpp"
#include "core/perception/test_scans.hpp"
#include "core/types/rng.hpp"

namespace mwf::perception {
namespace {

// A 1081-beam 0.25° scan of a room wall at 4 m (x = 4 line) with optional legs (circles r = 0.06 m).
LaserScan RoomScan(const std::vector<Eigen::Vector2d>& legs, double wall_x = 4.0) {
  LaserScan s = testing::MakeScan(1081, -0.75 * M_PI, 0.25 * M_PI / 180.0, 31.0f);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double c = std::cos(s.Angle(i));
    if (c > 0.05) s.ranges[i] = static_cast<float>(std::min(wall_x / c, 30.0));
  }
  for (const auto& l : legs) testing::DrawCircle(s, l.x(), l.y(), 0.06);
  return s;
}

// Forest trained on synthetic scans: leg circles vs. walls and boxes.
LegForest SyntheticForest(const PerceptionConfig& cfg) {
  std::vector<FeatureVector> x;
  std::vector<bool> y;
  Rng rng(7, "detector_test");
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d leg(rng.Uniform(1.0, 3.0), rng.Uniform(-1.0, 1.0));
    const Eigen::Vector2d leg2 = leg + Eigen::Vector2d(rng.Uniform(-0.3, 0.3), rng.Uniform(0.2, 0.4));
    const LaserScan s = RoomScan({leg, leg2}, rng.Uniform(3.5, 6.0));
    for (const auto& smp : ClusterSamples(s, cfg)) {
      x.push_back(smp.features);
      y.push_back(false);
    }
    for (const auto& smp : PositiveSamples(s, {leg, leg2}, cfg, 0.1)) {
      x.push_back(smp.features);
      y.push_back(true);
    }
  }
  // Labels from PositiveSamples override the "all clusters" entries at the same features.
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (y[j] && !y[i] && x[i] == x[j]) y[i] = true;
    }
  }
  ForestTrainOptions o;
  o.num_trees = 20;
  LegForest f;
  f.Train(x, y, o);
  return f;
}

TEST(LegDetectorTest, EmptyAndInvalidScansGiveNoDetections) {
  const PerceptionConfig cfg;
  const LegDetector det(cfg, SyntheticForest(cfg));
  LaserScan empty = testing::MakeScan(0, 0.0, 0.01, 1.0f);
  EXPECT_TRUE(det.Detect(empty).empty());
  EXPECT_TRUE(det.Classify(empty).empty());
  LaserScan nan = testing::MakeScan(1081, -2.0, 0.004, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(det.Detect(nan).empty());
  LaserScan inf = testing::MakeScan(1081, -2.0, 0.004, std::numeric_limits<float>::infinity());
  EXPECT_TRUE(det.Detect(inf).empty());
}

TEST(LegDetectorTest, InconsistentScanHeadersAreAClearError) {
  const PerceptionConfig cfg;
  const LegDetector det(cfg, SyntheticForest(cfg));
  LaserScan s = RoomScan({{2.0, 0.4}});
  s.angle_increment = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(det.Detect(s), std::invalid_argument);
  s = RoomScan({{2.0, 0.4}});
  s.ranges.resize(500);  // angle fields say 1081 beams
  try {
    det.Detect(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("500"), std::string::npos) << e.what();
  }
}

TEST(LegDetectorTest, FindsTwoLegsInARoom) {
  const PerceptionConfig cfg;
  const LegDetector det(cfg, SyntheticForest(cfg));
  const std::vector<Eigen::Vector2d> legs = {{2.0, 0.4}, {2.1, 0.1}};
  const auto found = det.Detect(RoomScan(legs, 5.0));
  ASSERT_EQ(found.size(), 2u);
  for (const auto& d : found) {
    EXPECT_TRUE(std::isfinite(d.confidence));
    EXPECT_GE(d.confidence, cfg.min_confidence);
    double best = 1e9;
    for (const auto& l : legs) best = std::min(best, (d.position - l).norm());
    EXPECT_LT(best, 0.08);
  }
  // The wall pieces are classified too (non-legs), with finite confidences.
  const auto all = det.Classify(RoomScan(legs, 5.0));
  EXPECT_GT(all.size(), 2u);
}

TEST(LegDetectorTest, ClustersOutsideTheRangeWindowAreNeverLegs) {
  PerceptionConfig cfg;
  LegForest forest = SyntheticForest(cfg);
  cfg.max_cluster_range_m = 1.5;
  const LegDetector det(cfg, forest);
  EXPECT_TRUE(det.Detect(RoomScan({{2.0, 0.4}})).empty());
}

TEST(LegDetectorTest, ClustersWiderThanTheWidthWindowAreNeverLegs) {
  PerceptionConfig cfg;
  LegForest forest = SyntheticForest(cfg);
  cfg.max_cluster_width_m = 0.05;  // narrower than a 0.12 m leg
  const LegDetector det(cfg, forest);
  EXPECT_TRUE(det.Detect(RoomScan({{2.0, 0.4}})).empty());
  for (const auto& c : det.Classify(RoomScan({{2.0, 0.4}}))) EXPECT_EQ(c.confidence, 0.0);
}

TEST(LegDetectorTest, MissingModelFileIsAClearError) {
  PerceptionConfig cfg;
  cfg.model_path = "/nonexistent/legs.yml";
  try {
    LegDetector det(cfg);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/legs.yml"), std::string::npos);
  }
}

TEST(PerceptionConfigTest, DefaultModelFollowsTheScannerResolution) {
  // models/README.md: legs_real where real labelled scans exist (0.3–0.45°/beam), legs_combined
  // at every other resolution.
  const double deg = M_PI / 180.0;
  EXPECT_EQ(DefaultModelPath(), ModelDirectory() + "/legs_combined.yml.gz");
  for (const double r : {0.25, -0.25, 0.5, 1.0})  // -0.25: reversed scans
    EXPECT_EQ(DefaultModelPath(r * deg), ModelDirectory() + "/legs_combined.yml.gz") << r << " deg/beam";
  for (const double r : {0.33, 0.352, -0.352, 0.44})
    EXPECT_EQ(DefaultModelPath(r * deg), ModelDirectory() + "/legs_real.yml.gz") << r << " deg/beam";
}

TEST(PerceptionConfigTest, LoadsAndValidates) {
  auto doc = config::LoadString("cluster_distance_m: 0.2\nmin_cluster_points: 4\nmin_confidence: 0.5\n", "p.yaml");
  config::MapReader r(doc.root, doc.file);
  const PerceptionConfig c = LoadPerceptionConfig(r);
  EXPECT_EQ(c.cluster_distance_m, 0.2);
  EXPECT_EQ(c.min_cluster_points, 4);
  EXPECT_EQ(c.min_confidence, 0.5);
  for (const char* bad : {"min_confidence: 1.5\n", "cluster_distance_m: 0\n", "min_cluster_points: 0\n",
                          "max_cluster_range_m: -1\n", "alpha: 0.1\n",
                          "max_cluster_width_m: 0\n", "min_cluster_range_m: 5\nmax_cluster_range_m: 4\n"}) {
    auto d = config::LoadString(bad, "bad.yaml");
    config::MapReader rb(d.root, d.file);
    EXPECT_THROW(LoadPerceptionConfig(rb), config::ConfigError) << bad;
  }
}

// ToYaml writes every key the loader reads (and no other: the loader rejects unknown keys).
TEST(PerceptionConfigTest, WritesTheKeysItReads) {
  PerceptionConfig changed;
  changed.cluster_distance_m = 0.1;
  changed.min_cluster_points = 5;
  changed.model_path = "models/other.yml.gz";
  changed.min_cluster_range_m = 0.2;
  changed.max_cluster_width_m = 0.7;
  for (const PerceptionConfig& c : {PerceptionConfig{}, changed}) {
    const YAML::Node n = ToYaml(c);
    EXPECT_TRUE(config::testing::ReloadAsText(n, LoadPerceptionConfig) == c) << YAML::Dump(n);
  }
}

}  // namespace
}  // namespace mwf::perception
