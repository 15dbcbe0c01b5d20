#include "core/types/laser_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf {
namespace {

LaserScan Utm30() {
  LaserScan s;
  s.angle_min = -135.0 * M_PI / 180.0;
  s.angle_increment = 0.25 * M_PI / 180.0;
  s.angle_max = s.angle_min + 1080 * s.angle_increment;
  s.range_min = 0.1;
  s.range_max = 30.0;
  s.ranges.assign(1081, 5.0f);
  return s;
}

TEST(LaserScan, ValidityFollowsRosSemantics) {
  LaserScan s = Utm30();
  s.ranges[0] = std::nanf("");
  s.ranges[1] = 0.05f;
  s.ranges[2] = 31.0f;
  s.ranges[3] = INFINITY;
  EXPECT_FALSE(s.IsValid(0));
  EXPECT_FALSE(s.IsValid(1));
  EXPECT_FALSE(s.IsValid(2));
  EXPECT_FALSE(s.IsValid(3));
  EXPECT_TRUE(s.IsValid(4));
  EXPECT_NEAR(s.Angle(540), 0.0, 1e-12);
  EXPECT_NEAR(s.Point(540).x(), 5.0, 1e-6);
}

TEST(LaserScan, ConsistencyCheck) {
  LaserScan s = Utm30();
  EXPECT_FALSE(CheckScanConsistency(s).has_value());
  s.ranges.resize(900);
  ASSERT_TRUE(CheckScanConsistency(s).has_value());
  EXPECT_NE(CheckScanConsistency(s)->find("900 ranges"), std::string::npos);
  s = Utm30();
  s.angle_increment = 0;
  EXPECT_TRUE(CheckScanConsistency(s).has_value());
  s = Utm30();
  s.ranges.clear();
  EXPECT_TRUE(CheckScanConsistency(s).has_value());
  for (const double stamp : {NAN, INFINITY}) {
    s = Utm30();
    s.stamp_s = stamp;
    ASSERT_TRUE(CheckScanConsistency(s).has_value());
    EXPECT_NE(CheckScanConsistency(s)->find("stamp must be finite"), std::string::npos);
  }
}

}  // namespace
}  // namespace mwf
