#include "core/tracking/detector_input.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace mwf::tracking {
namespace {

TEST(DetectorInput, LegsBecomeDetectionsAndOtherClustersStaticPoints) {
  LaserScan s;
  s.stamp_s = 2.5;
  s.angle_min = 0.0;
  s.angle_increment = 0.01;
  s.angle_max = 0.05;
  s.range_min = 0.1;
  s.range_max = 10.0;
  s.ranges = {1.0f, 1.0f, 1.0f, 3.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f};
  perception::ClassifiedCluster leg;
  leg.centre = {1.0, 0.01};
  leg.confidence = 0.8;
  leg.is_leg = true;
  leg.first_beam = 0;
  leg.last_beam = 2;
  perception::ClassifiedCluster wall;
  wall.confidence = 0.1;
  wall.first_beam = 3;
  wall.last_beam = 5;
  const TrackerInput in = MakeTrackerInput(s, {leg, wall}, Pose2{1.0, 2.0, 0.0});
  EXPECT_EQ(in.stamp_s, 2.5);
  EXPECT_EQ(in.scan_in_odom.y, 2.0);
  ASSERT_EQ(in.legs.size(), 1u);
  EXPECT_EQ(in.legs[0].position, leg.centre);
  EXPECT_EQ(in.legs[0].confidence, 0.8);
  ASSERT_EQ(in.static_points.size(), 2u);  // the NaN beam is not a point
  EXPECT_NEAR(in.static_points[0].x(), 3.0 * std::cos(0.03), 1e-6);
  EXPECT_NEAR(in.static_points[1].y(), 3.0 * std::sin(0.05), 1e-6);
}

}  // namespace
}  // namespace mwf::tracking
