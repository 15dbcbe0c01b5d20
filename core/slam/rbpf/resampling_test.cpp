#include "core/slam/rbpf/resampling.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace mwf::slam::rbpf {
namespace {

TEST(Resampling, NormalisesLogWeights) {
  const std::vector<double> w = NormalizeLogWeights({0.0, std::log(3.0), -1000.0}, 1.0);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-15);
  EXPECT_NEAR(w[0], 0.25, 1e-12);
  EXPECT_NEAR(w[1], 0.75, 1e-12);
  EXPECT_NEAR(w[2], 0.0, 1e-300);
  // The gain flattens: gain 0.5 turns exp(l) into sqrt.
  const std::vector<double> g = NormalizeLogWeights({0.0, std::log(4.0)}, 0.5);
  EXPECT_NEAR(g[0], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(g[1], 2.0 / 3.0, 1e-12);
  EXPECT_THROW(NormalizeLogWeights({0.0, std::nan("")}, 1.0), std::invalid_argument);
}

TEST(Resampling, EffectiveSampleSize) {
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>(30, 1.0 / 30)), 30.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize({1.0, 0.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize({0.5, 0.5, 0.0, 0.0}), 2.0);
  EXPECT_NEAR(EffectiveSampleSize({0.25, 0.75}), 1.0 / (0.0625 + 0.5625), 1e-12);
}

TEST(Resampling, LowVarianceDrawsProportionally) {
  Rng rng(3, "resample");
  const std::vector<double> w = {0.5, 0.25, 0.125, 0.125, 0.0, 0.0, 0.0, 0.0};
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<int> idx = LowVarianceResample(w, rng);
    ASSERT_EQ(idx.size(), w.size());
    EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
    std::vector<int> count(w.size(), 0);
    for (int i : idx) ++count[static_cast<std::size_t>(i)];
    // N·w = 4, 2, 1, 1, 0...: systematic resampling reproduces these counts exactly.
    EXPECT_EQ(count[0], 4);
    EXPECT_EQ(count[1], 2);
    EXPECT_EQ(count[2], 1);
    EXPECT_EQ(count[3], 1);
    // After resampling the weights are uniform again: N_eff = N.
    EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>(idx.size(), 1.0 / idx.size())), 8.0);
  }
}

TEST(Resampling, UniformWeightsKeepEveryParticle) {
  Rng rng(4, "resample");
  const std::vector<int> idx = LowVarianceResample(std::vector<double>(30, 1.0 / 30), rng);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(idx[static_cast<std::size_t>(i)], i);
}

}  // namespace
}  // namespace mwf::slam::rbpf
