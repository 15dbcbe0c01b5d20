// The shipped default model for the simulated UTM-30LX finds the simulator's legs (per-beam labels).
#include <gtest/gtest.h>

#include "bench/train_legs/sim_data.hpp"
#include "core/perception/leg_detector.hpp"
#include "core/perception/leg_forest.hpp"
#include "core/perception/perception_config.hpp"

namespace mwf::perception {
namespace {

TEST(LegDetectorSim, DefaultModelFindsSimulatedLegs) {
  // Seed 99 was never used for training (shipped models use seed 1).
  const auto runs = SimulateScenarios(200, 99);
  const PerceptionConfig config;
  std::vector<LabelledSample> samples;
  for (const auto& run : runs) {
    for (const auto& s : run) {
      ASSERT_EQ(s.scan.size(), 1081u);
      for (auto& x : BeamLabelledSamples(s.scan, s.beam_is_leg, config)) samples.push_back(x);
    }
  }
  LegForest forest;
  forest.Load(DefaultModelPath(runs.front().front().scan.angle_increment));
  const DetectionCounts c = Evaluate(forest, samples, config.min_confidence);
  PerceptionConfig with_model = config;
  ChooseLegModel(with_model, runs.front().front().scan.angle_increment);
  const LegDetector detector(with_model);  // the default model; simulated scans have consistent headers
  for (const auto& s : runs.front()) {
    for (const auto& d : detector.Detect(s.scan)) EXPECT_TRUE(d.position.allFinite());
  }
  ASSERT_GT(c.true_pos + c.false_neg, 50);
  // Shipped combined model on held-out sim data: P 0.92, R 0.94 (models/legs_combined.json).
  EXPECT_GE(c.Recall(), 0.85) << c.true_pos << "/" << c.true_pos + c.false_neg;
  EXPECT_GE(c.Precision(), 0.80) << c.true_pos << "/" << c.true_pos + c.false_pos;
}

TEST(LegDetectorSim, SimulatedDataIsDeterministic) {
  const auto a = SimulateScenarios(40, 5);
  const auto b = SimulateScenarios(40, 5);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size());
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      EXPECT_EQ(a[k][i].scan.ranges, b[k][i].scan.ranges);
      EXPECT_EQ(a[k][i].beam_is_leg, b[k][i].beam_is_leg);
    }
  }
}

}  // namespace
}  // namespace mwf::perception
