#include "core/types/odometry_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf {
namespace {

TEST(InterpolateOdometry, BetweenMessagesAlongTheirMotionElseMissing) {
  const std::vector<Odometry> odom = {{1.0, {0, 0, 0}, {}}, {2.0, {1, 0, 0.4}, {}}, {5.0, {2, 0, 0.4}, {}}};
  const Odometry half = InterpolateOdometry(odom, 1.5);
  EXPECT_DOUBLE_EQ(half.stamp_s, 1.5);
  EXPECT_NEAR(half.pose.theta, 0.2, 1e-12);
  EXPECT_NEAR(half.pose.x, 0.5, 1e-12);  // half the relative motion (1, 0, 0.4) from the first
  EXPECT_DOUBLE_EQ(InterpolateOdometry(odom, 2.0).pose.x, 1.0);      // at a message: its pose
  EXPECT_DOUBLE_EQ(InterpolateOdometry(odom, 0.97).pose.x, 0.0);     // just before the first
  EXPECT_TRUE(std::isnan(InterpolateOdometry(odom, 0.9).pose.x));    // well before it
  EXPECT_TRUE(std::isnan(InterpolateOdometry(odom, 3.0).pose.x));    // in a 3 s gap
  EXPECT_FALSE(std::isnan(InterpolateOdometry(odom, 3.0, 5.0).pose.x));  // a gap allowed to 5 s
  EXPECT_TRUE(std::isnan(InterpolateOdometry(odom, 5.01).pose.x));   // after the last
  EXPECT_TRUE(std::isnan(InterpolateOdometry({}, 1.0).pose.x));
}

}  // namespace
}  // namespace mwf
