#include "core/tracking/kalman.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace mwf::tracking {
namespace {

TEST(LegKalman, StartsAtPositionWithP0) {
  const LegKalman kf({1.0, 2.0}, KalmanConfig{});
  EXPECT_EQ(kf.state(), Eigen::Vector4d(1, 2, 0, 0));
  EXPECT_EQ(kf.covariance(), Eigen::Matrix4d::Identity() * 0.05);
}

TEST(LegKalman, PredictAndUpdateMatchHandComputedSteps) {
  LegKalman kf({1.0, 2.0}, KalmanConfig{});
  kf.Predict(0.025);
  // P = A·0.05I·Aᵀ + 0.05I: P00 = 0.05(1+Δt²)+0.05, P02 = 0.05Δt, P22 = 0.1.
  EXPECT_NEAR(kf.covariance()(0, 0), 0.10003125, 1e-15);
  EXPECT_NEAR(kf.covariance()(0, 2), 0.00125, 1e-15);
  EXPECT_NEAR(kf.covariance()(2, 2), 0.1, 1e-15);
  EXPECT_NEAR(kf.covariance()(0, 1), 0.0, 1e-15);
  kf.Update({1.5, 2.0});
  // K0 = P00/(P00+r), K2 = P02/(P00+r); x0 = 1 + 0.5·K0, ẋ = 0.5·K2.
  EXPECT_NEAR(kf.state()(0), 1.250039056397438, 1e-12);
  EXPECT_NEAR(kf.state()(1), 2.0, 1e-12);
  EXPECT_NEAR(kf.state()(2), 0.0031245117950320267, 1e-12);
  EXPECT_NEAR(kf.state()(3), 0.0, 1e-12);
  EXPECT_NEAR(kf.covariance()(0, 0), 0.050007811279487585, 1e-12);
  EXPECT_NEAR(kf.covariance()(2, 2), 0.09999218872051242, 1e-12);
  EXPECT_NEAR(kf.covariance()(0, 2), 0.0006249023590064054, 1e-12);
  EXPECT_NEAR(kf.covariance()(2, 0), 0.0006249023590064054, 1e-12);
}

TEST(LegKalman, ProcessNoiseScalesWithScanPeriod) {
  // At 10 Hz one prediction adds q·(0.1/0.025) = 4q: P00 = 0.05(1+0.01)+0.2.
  LegKalman kf({0.0, 0.0}, KalmanConfig{});
  kf.Predict(0.1);
  EXPECT_NEAR(kf.covariance()(0, 0), 0.2505, 1e-15);
  EXPECT_NEAR(kf.covariance()(0, 2), 0.005, 1e-15);
  EXPECT_NEAR(kf.covariance()(2, 2), 0.25, 1e-15);
  // Four 40 Hz steps add the same process noise as one 10 Hz step.
  LegKalman a({0, 0}, KalmanConfig{}), b({0, 0}, KalmanConfig{});
  for (int i = 0; i < 4; ++i) a.Predict(0.025);
  b.Predict(0.1);
  EXPECT_NEAR(a.covariance()(2, 2), b.covariance()(2, 2), 1e-12);
}

TEST(LegKalman, ConstantVelocityPrediction) {
  LegKalman kf({0.0, 0.0}, KalmanConfig{});
  for (int k = 1; k <= 200; ++k) {
    kf.Predict(0.025);
    kf.Update({0.025 * k, -0.05 * k});  // 1 m/s in x, -2 m/s in y
  }
  EXPECT_NEAR(kf.velocity().x(), 1.0, 0.05);
  EXPECT_NEAR(kf.velocity().y(), -2.0, 0.05);
}

TEST(LegKalman, IgnoresBadInput) {
  LegKalman kf({1.0, 1.0}, KalmanConfig{});
  const Eigen::Matrix4d p = kf.covariance();
  kf.Predict(-0.1);
  kf.Predict(0.0);
  kf.Predict(std::numeric_limits<double>::quiet_NaN());
  kf.Update({std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_EQ(kf.covariance(), p);
  EXPECT_EQ(kf.state(), Eigen::Vector4d(1, 1, 0, 0));
}

}  // namespace
}  // namespace mwf::tracking
