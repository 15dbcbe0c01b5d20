// Data tests on leg_tracker's labelled bags (../shared/data/leg_tracker_training): the shipped real
#include <fstream>
// model must find the labelled legs of the held-out bag (positive_7, never used in training).
#include <gtest/gtest.h>

#include <filesystem>

#include "bench/train_legs/real_data.hpp"
#include "core/perception/leg_forest.hpp"
#include "core/perception/perception_config.hpp"

namespace mwf::perception {
namespace {

const std::string kDir = MWF_SHARED_DIR "/data/leg_tracker_training";

TEST(LegDetectorRealData, ShippedModelFindsHeldOutLabelledLegs) {
  if (!std::filesystem::exists(kDir + "/positive_7_extracted.bag"))
    GTEST_SKIP() << "../shared/data absent: " << kDir << " not found";
  const std::vector<LabelledScan> scans = ReadLabelledBag(kDir + "/positive_7_extracted.bag");
  ASSERT_EQ(scans.size(), 267u);
  LegForest forest;
  forest.Load(ModelDirectory() + "/legs_real.yml.gz");
  const PerceptionConfig config;
  const LabelRecall r = MeasureLabelRecall(scans, config, forest);
  EXPECT_EQ(r.labels, 385);
  // Measured 297/385 = 0.771 (seed 1, see models/legs_real.json); margin for retraining.
  EXPECT_GE(r.Recall(), 0.70) << r.found << "/" << r.labels;
}

TEST(LegDetectorRealData, FewFalsePositivesOnHeldOutNegatives) {
  if (!std::filesystem::exists(kDir + "/negative_2.bag")) GTEST_SKIP() << "../shared/data absent: " << kDir << " not found";
  LegForest forest;
  forest.Load(ModelDirectory() + "/legs_real.yml.gz");
  const PerceptionConfig config;
  std::vector<LabelledSample> test;
  for (const char* topic : {"/left_scan", "/right_scan", "/rear_scan"}) {
    const std::vector<LaserScan> scans = ReadScanTopic(kDir + "/negative_2.bag", topic);
    ASSERT_GT(scans.size(), 400u);
    for (std::size_t i = scans.size() * 3 / 4; i < scans.size(); ++i)
      for (auto& s : ClusterSamples(scans[i], config)) test.push_back(s);
  }
  const DetectionCounts c = Evaluate(forest, test, config.min_confidence);
  ASSERT_GT(c.true_neg + c.false_pos, 1000);
  // Measured 579 / 8948 = 6.5 % of held-out negative clusters called legs.
  EXPECT_LE(static_cast<double>(c.false_pos) / static_cast<double>(c.true_neg + c.false_pos), 0.09);
}

TEST(LegDetectorRealData, CorruptBagIsAClearError) {
  const std::string path = (std::filesystem::temp_directory_path() / "mwf_percept_bad.bag").string();
  { std::ofstream(path) << "#ROSBAG V2.0\nnot really"; }
  EXPECT_THROW(ReadLabelledBag(path), std::exception);
  EXPECT_THROW(ReadLabelledBag("/nonexistent/x.bag"), std::exception);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mwf::perception
