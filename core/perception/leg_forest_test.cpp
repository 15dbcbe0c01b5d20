#include "core/perception/leg_forest.hpp"

#include <gtest/gtest.h>

#include <opencv2/ml.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/types/rng.hpp"

namespace mwf::perception {
namespace {

// Two overlapping Gaussian classes in feature space: legs centred at +0.5, non-legs at −0.5.
void MakeData(std::uint64_t seed, int n, std::vector<FeatureVector>& x, std::vector<bool>& y) {
  Rng rng(seed, "forest_test");
  for (int i = 0; i < n; ++i) {
    const bool leg = i % 3 == 0;
    FeatureVector f{};
    for (auto& v : f) v = static_cast<float>(rng.Normal(leg ? 0.5 : -0.5, 1.0));
    x.push_back(f);
    y.push_back(leg);
  }
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mwf_percept_" + name)).string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

ForestTrainOptions SmallForest(std::uint64_t seed) {
  ForestTrainOptions o;
  o.num_trees = 15;
  o.max_depth = 8;
  o.seed = seed;
  return o;
}

TEST(LegForestTest, LearnsSeparableClassesAndConfidenceIsAFraction) {
  std::vector<FeatureVector> x;
  std::vector<bool> y;
  MakeData(1, 600, x, y);
  LegForest forest;
  EXPECT_EQ(forest.Confidence(x[0]), 0.0);  // untrained
  forest.Train(x, y, SmallForest(3));
  ASSERT_EQ(forest.num_trees(), 15);
  FeatureVector leg{}, not_leg{};
  leg.fill(2.0f);
  not_leg.fill(-2.0f);
  EXPECT_GT(forest.Confidence(leg), 0.9);
  EXPECT_LT(forest.Confidence(not_leg), 0.1);
  for (const auto& f : x) {
    const double c = forest.Confidence(f);
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
    EXPECT_DOUBLE_EQ(c * 15.0, std::round(c * 15.0));
  }
}

TEST(LegForestTest, SaveLoadRoundTripGivesIdenticalPredictionsAndMatchesOpenCvVotes) {
  std::vector<FeatureVector> x, probe;
  std::vector<bool> y, unused;
  MakeData(2, 500, x, y);
  MakeData(9, 300, probe, unused);
  LegForest a;
  a.Train(x, y, SmallForest(5));
  for (const std::string name : {"round_trip.yml", "round_trip.yml.gz"}) {
    const std::string path = TempPath(name);
    a.Save(path);
    LegForest b;
    b.Load(path);
    cv::Ptr<cv::ml::RTrees> cv_model = cv::ml::RTrees::load(path);
    for (const auto& f : probe) {
      ASSERT_EQ(a.Confidence(f), b.Confidence(f));
      cv::Mat row(1, kNumFeatures, CV_32F, const_cast<float*>(f.data()));
      cv::Mat votes;
      cv_model->getVotes(row, votes, 0);
      const int leg_col = votes.at<int>(0, 0) == 1 ? 0 : 1;  // row 0 holds the class labels
      EXPECT_DOUBLE_EQ(b.Confidence(f), votes.at<int>(1, leg_col) / 15.0);
    }
    std::filesystem::remove(path);
  }
}

TEST(LegForestTest, TrainingIsDeterministicPerSeed) {
  std::vector<FeatureVector> x;
  std::vector<bool> y;
  MakeData(4, 400, x, y);
  LegForest a, b, c;
  a.Train(x, y, SmallForest(11));
  b.Train(x, y, SmallForest(11));
  c.Train(x, y, SmallForest(12));
  a.Save(TempPath("det_a.yml"));
  b.Save(TempPath("det_b.yml"));
  c.Save(TempPath("det_c.yml"));
  EXPECT_EQ(ReadAll(TempPath("det_a.yml")), ReadAll(TempPath("det_b.yml")));
  EXPECT_NE(ReadAll(TempPath("det_a.yml")), ReadAll(TempPath("det_c.yml")));
  for (const char* n : {"det_a.yml", "det_b.yml", "det_c.yml"}) std::filesystem::remove(TempPath(n));
}

TEST(LegForestTest, MissingAndCorruptModelFilesNameTheFile) {
  LegForest f;
  const std::string missing = TempPath("does_not_exist.yml");
  try {
    f.Load(missing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  for (const std::string text : {"garbage {{{ [[\n\x01\x02", "%YAML:1.0\n---\nsomething: 3\n", ""}) {
    const std::string path = TempPath("corrupt.yml");
    std::ofstream(path, std::ios::binary) << text;
    try {
      f.Load(path);
      FAIL() << "no error for: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(f.trained());
    std::filesystem::remove(path);
  }
  EXPECT_THROW(f.Save(TempPath("untrained.yml")), std::runtime_error);
}

TEST(LegForestTest, RejectsSingleClassTraining) {
  std::vector<FeatureVector> x(5);
  std::vector<bool> y(5, true);
  LegForest f;
  EXPECT_THROW(f.Train(x, y, SmallForest(1)), std::invalid_argument);
  EXPECT_THROW(f.Train(x, std::vector<bool>(4, true), SmallForest(1)), std::invalid_argument);
}

}  // namespace
}  // namespace mwf::perception
