#include "sim/sensors/wheel_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mwf::sim {
namespace {

OdometryConfig Quiet() {
  OdometryConfig c;
  c.trans_scale_sigma = c.trans_noise_m_per_sqrt_m = 0.0;
  c.rot_scale_sigma = c.rot_noise_rad_per_sqrt_rad = 0.0;
  c.drift_sigma_rad_per_m = c.drift_noise_rad_per_sqrt_m = 0.0;
  return c;
}

// Drives 10 m straight along +x from (1, 2, 0) in 0.02 s steps of 1 cm; returns the final odometry.
Odometry DriveStraight(const OdometryConfig& c, std::uint64_t seed) {
  const Pose2 start{1, 2, 0};
  WheelOdometry odo(c, Rng(seed, "odometry"), start);
  odo.Update(start, 0.0);
  Odometry last;
  for (int i = 1; i <= 1000; ++i) last = odo.Update({1 + 0.01 * i, 2, 0}, 0.02 * i);
  return last;
}

struct Stats {
  double mean = 0, std = 0;
};
Stats Of(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(v.size() - 1));
  return s;
}

TEST(WheelOdometry, ExactWithoutNoiseAndStartsAtIdentity) {
  const Odometry o = DriveStraight(Quiet(), 1);
  EXPECT_NEAR(o.pose.x, 10.0, 1e-9);
  EXPECT_NEAR(o.pose.y, 0.0, 1e-12);
  EXPECT_NEAR(o.twist.vx, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(o.stamp_s, 20.0);
}

TEST(WheelOdometry, FollowsTurnsInTheOdomFrame) {
  const Pose2 start{0, 0, M_PI / 2};
  WheelOdometry odo(Quiet(), Rng(1, "odometry"), start);
  odo.Update(start, 0.0);
  // Quarter circle of radius 1 to the left: world (0,0,90°) → (-1, 1, 180°).
  Odometry o;
  for (int i = 1; i <= 100; ++i) {
    const double a = M_PI / 2 * i / 100;
    o = odo.Update({std::cos(a) - 1, std::sin(a), M_PI / 2 + a}, 0.02 * i);
  }
  EXPECT_NEAR(o.pose.x, 1.0, 1e-9);  // odom frame: start heading is +x
  EXPECT_NEAR(o.pose.y, 1.0, 1e-9);
  EXPECT_NEAR(o.pose.theta, M_PI / 2, 1e-9);
}

TEST(WheelOdometry, RandomWalkStdGrowsWithSqrtDistance) {
  OdometryConfig c = Quiet();
  c.trans_noise_m_per_sqrt_m = 0.01;
  std::vector<double> err;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) err.push_back(DriveStraight(c, seed).pose.x - 10.0);
  const Stats s = Of(err);
  EXPECT_NEAR(s.std, 0.01 * std::sqrt(10.0), 0.15 * 0.0316);  // 400 samples: std within ~7 %
  EXPECT_NEAR(s.mean, 0.0, 3 * 0.0316 / 20);
}

TEST(WheelOdometry, SystematicScaleGrowsLinearlyWithDistance) {
  OdometryConfig c = Quiet();
  c.trans_scale_mean = 0.02;
  c.trans_scale_sigma = 0.01;
  std::vector<double> err;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) err.push_back(DriveStraight(c, seed).pose.x - 10.0);
  const Stats s = Of(err);
  EXPECT_NEAR(s.mean, 0.2, 3 * 0.1 / 20);  // 2 % of 10 m
  EXPECT_NEAR(s.std, 0.1, 0.015);          // 1 % of 10 m
}

TEST(WheelOdometry, HeadingDriftPerMetre) {
  OdometryConfig c = Quiet();
  c.drift_mean_rad_per_m = 0.001;
  c.drift_noise_rad_per_sqrt_m = 0.004;
  std::vector<double> err;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) err.push_back(DriveStraight(c, seed).pose.theta);
  const Stats s = Of(err);
  EXPECT_NEAR(s.mean, 0.01, 3 * 0.0126 / 20);
  EXPECT_NEAR(s.std, 0.004 * std::sqrt(10.0), 0.15 * 0.0126);
}

TEST(WheelOdometry, RotationNoisePerRadian) {
  OdometryConfig c = Quiet();
  c.rot_noise_rad_per_sqrt_rad = 0.02;
  std::vector<double> err;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    WheelOdometry odo(c, Rng(seed, "odometry"), {});
    odo.Update({}, 0.0);
    Odometry o;
    for (int i = 1; i <= 100; ++i) o = odo.Update({0, 0, 0.02 * i}, 0.02 * i);  // turn 2 rad in place
    err.push_back(o.pose.theta - 2.0);
    EXPECT_DOUBLE_EQ(o.pose.x, 0.0);
  }
  const Stats s = Of(err);
  EXPECT_NEAR(s.std, 0.02 * std::sqrt(2.0), 0.15 * 0.0283);
}

TEST(WheelOdometry, SameSeedSameOutputDifferentSeedDiffers) {
  const OdometryConfig c;  // defaults
  EXPECT_EQ(DriveStraight(c, 5).pose.x, DriveStraight(c, 5).pose.x);
  EXPECT_NE(DriveStraight(c, 5).pose.x, DriveStraight(c, 6).pose.x);
}

TEST(OdometryConfigLoad, RejectsNegativeNoise) {
  auto doc = config::LoadString("trans_noise_m_per_sqrt_m: -0.1\n", "o.yaml");
  config::MapReader r(doc.root, doc.file);
  EXPECT_THROW(LoadOdometryConfig(r), config::ConfigError);
}

}  // namespace
}  // namespace mwf::sim
