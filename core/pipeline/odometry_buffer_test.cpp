#include "core/pipeline/odometry_buffer.hpp"

#include <gtest/gtest.h>

namespace mwf::pipeline {
namespace {

Odometry O(double t, double x, double theta, double vx = 0.0) {
  Odometry o;
  o.stamp_s = t;
  o.pose = {x, 0.0, theta};
  o.twist.vx = vx;
  return o;
}

TEST(OdometryBuffer, InterpolatesBetweenMessages) {
  OdometryBuffer b;
  EXPECT_FALSE(b.At(0.0));
  b.Add(O(0.00, 0.0, 0.0));
  b.Add(O(0.02, 0.2, 0.1));
  const auto o = b.At(0.005);
  ASSERT_TRUE(o);
  EXPECT_NEAR(o->pose.theta, 0.025, 1e-12);
  EXPECT_NEAR(o->pose.x, 0.05, 2e-3);
  EXPECT_DOUBLE_EQ(b.At(0.02)->pose.x, 0.2);
}

TEST(OdometryBuffer, ExtrapolatesBrieflyThenReportsStale) {
  OdometryBuffer b(2.0, 0.1);
  b.Add(O(1.0, 1.0, 0.0, 0.5));
  EXPECT_NEAR(b.At(1.05)->pose.x, 1.025, 1e-12);
  EXPECT_FALSE(b.At(1.2));  // stale odometry
  EXPECT_FALSE(b.At(0.5));  // before the history
}

TEST(OdometryBuffer, DropsOutOfOrderAndNonFinite) {
  OdometryBuffer b;
  EXPECT_TRUE(b.Add(O(1.0, 0.0, 0.0)));
  EXPECT_FALSE(b.Add(O(0.9, 5.0, 0.0)));
  EXPECT_FALSE(b.Add(O(1.1, NAN, 0.0)));
  EXPECT_EQ(*b.LatestStamp(), 1.0);
}

}  // namespace
}  // namespace mwf::pipeline
