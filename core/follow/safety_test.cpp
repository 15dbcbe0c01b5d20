#include "core/follow/safety.hpp"

#include <gtest/gtest.h>

#include "core/follow/test_scans.hpp"

namespace mwf::follow {
namespace {

using test_scans::ScanWithObstacleAhead;

TEST(Safety, PersonSteppingInFrontStopsTheRobot) {
  const SafetyConfig c;
  const Pose2 laser{0.2, 0.0, 0.0};
  const Twist go{1.0, 0.0, 0.0};
  EXPECT_NEAR(LimitForSafety(go, ScanWithObstacleAhead(5.0, 3), laser, std::nullopt, c).command.vx, 1.0, 1e-9);
  // A person 0.6 m in front of the laser: its nearest in-corridor point is the 5° edge beam,
  // 0.2 + 0.6·cos 5° − 0.276 = 0.5217 m ahead of the body.
  const SafetyResult slow = LimitForSafety(go, ScanWithObstacleAhead(0.6, 5), laser, std::nullopt, c);
  EXPECT_TRUE(slow.limited);
  EXPECT_NEAR(slow.free_distance_m, 0.2 + 0.6 * std::cos(5.0 * M_PI / 180.0) - 0.276, 1e-6);
  EXPECT_LT(slow.command.vx, 0.35);
  EXPECT_GT(slow.command.vx, 0.0);
  const SafetyResult stop = LimitForSafety(go, ScanWithObstacleAhead(0.3, 10), laser, std::nullopt, c);
  EXPECT_EQ(stop.command.vx, 0.0);
}

TEST(Safety, IgnoresTheTargetsOwnPointsAndObstaclesBeside) {
  const SafetyConfig c;
  const Pose2 laser{0.2, 0.0, 0.0};
  const Twist go{1.0, 0.0, 0.5};
  const Eigen::Vector2d target{1.2, 0.0};  // base frame: the followed person straight ahead
  EXPECT_NEAR(LimitForSafety(go, ScanWithObstacleAhead(1.0, 4), laser, target, c).command.vx, 1.0, 1e-9);
  // Points 2 m off to the side (beam at 90°) are outside the swept corridor.
  LaserScan side = ScanWithObstacleAhead(5.0, 0);
  side.ranges[900] = 0.5f;  // +90°
  EXPECT_NEAR(LimitForSafety(go, side, laser, std::nullopt, c).command.vx, 1.0, 1e-9);
}

// An obstacle straight ahead at 0.5 m: the nearest free heading is found beside it, and a free
// desired heading is kept as it is.
TEST(Safety, SteersToTheNearestFreeHeading) {
  const SafetyConfig c;
  const LaserScan blocked = ScanWithObstacleAhead(0.8, 12);
  const Pose2 laser{0.2, 0.0, 0.0};
  EXPECT_LT(FreeDistance(blocked, laser, 0.0, std::nullopt, c), 0.8);
  const double h = SteerAroundObstacles(blocked, laser, 0.0, 1.0, std::nullopt, c);
  EXPECT_GT(std::abs(h), 0.2);
  EXPECT_GE(FreeDistance(blocked, laser, h, std::nullopt, c), 1.0);
  EXPECT_DOUBLE_EQ(SteerAroundObstacles(ScanWithObstacleAhead(5.0, 3), laser, 0.3, 1.0, std::nullopt, c), 0.3);
}

TEST(Safety, NeverBackwardsNorSideways) {
  const SafetyResult r = LimitForSafety({-0.5, 0.3, 0.0}, ScanWithObstacleAhead(5.0, 3), Pose2{}, std::nullopt, {});
  EXPECT_EQ(r.command.vx, 0.0);
  EXPECT_EQ(r.command.vy, 0.0);
  EXPECT_TRUE(r.limited);
}

}  // namespace
}  // namespace mwf::follow
