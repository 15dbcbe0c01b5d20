#include "core/types/rng.hpp"

#include <gtest/gtest.h>

namespace mwf {
namespace {

TEST(Rng, SameSeedAndNameGiveSameStream) {
  Rng a(42, "laser"), b(42, "laser"), c(42, "odometry");
  for (int i = 0; i < 100; ++i) {
    const auto va = a.Next();
    EXPECT_EQ(va, b.Next());
    EXPECT_NE(va, c.Next());
  }
}

TEST(Rng, NormalHasRightMoments) {
  Rng r(7, "n");
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double v = r.Normal(1.0, 2.0);
    sum += v;
    sq += v * v;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sq / n - mean * mean), 2.0, 0.02);
}

}  // namespace
}  // namespace mwf
