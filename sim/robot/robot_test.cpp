#include "sim/robot/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf::sim {
namespace {

constexpr double kDt = 0.005;

// An empty 20 m × 20 m room centred on the origin, or a wall at x = wall_x when wall_x > 0.
world::Geometry Room(double wall_x = 0.0) {
  world::Geometry g;
  g.name = "room";
  g.walls.push_back({{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}, true, "w"});
  if (wall_x > 0) g.walls.push_back({{{wall_x, -5}, {wall_x, 5}}, false, "w"});
  return g;
}

TEST(VelocityLimiter, ClampsSpeedAndRampsAcceleration) {
  VelocityLimiter lim(DingoConfig(BaseType::kDingoD));
  lim.Command({5.0, 1.0, -9.0}, 0.0);
  EXPECT_DOUBLE_EQ(lim.target().vx, 1.3);
  EXPECT_DOUBLE_EQ(lim.target().vy, 0.0);  // differential base ignores vy
  EXPECT_DOUBLE_EQ(lim.target().wz, -4.0);
  const Twist v = lim.Update(0.0, 0.1);
  EXPECT_NEAR(v.vx, 0.1, 1e-12);   // 1.0 m/s² · 0.1 s
  EXPECT_NEAR(v.wz, -0.2, 1e-12);  // 2.0 rad/s² · 0.1 s
}

TEST(VelocityLimiter, HolonomicLimitsTheSpeedVector) {
  VelocityLimiter lim(DingoConfig(BaseType::kDingoO));
  lim.Command({3.0, 4.0, 0.0}, 0.0);
  EXPECT_NEAR(std::hypot(lim.target().vx, lim.target().vy), 1.3, 1e-12);
  EXPECT_NEAR(lim.target().vy / lim.target().vx, 4.0 / 3.0, 1e-12);
  for (int i = 0; i < 1000; ++i) lim.Update(i * kDt, kDt);
  EXPECT_NEAR(lim.target().vx, 0.78, 1e-12);  // still commanded at t = 0 but timed out by now
  EXPECT_DOUBLE_EQ(lim.applied().vx, 0.0);
}

TEST(VelocityLimiter, CommandTimeoutDeceleratesToStop) {
  VelocityLimiter lim(DingoConfig(BaseType::kDingoD));
  double t = 0.0;
  for (; t < 2.0; t += kDt) {
    lim.Command({0.5, 0, 1.0}, t);
    lim.Update(t, kDt);
  }
  EXPECT_NEAR(lim.applied().vx, 0.5, 1e-9);
  EXPECT_NEAR(lim.applied().wz, 1.0, 1e-9);
  const double last = t - kDt;
  // Within the timeout the velocity holds.
  lim.Update(last + 0.2, kDt);
  EXPECT_NEAR(lim.applied().vx, 0.5, 1e-9);
  // After it, the base decelerates at the limit: 0.5 m/s at 1 m/s² takes 0.5 s.
  lim.Update(last + 0.3, kDt);
  EXPECT_NEAR(lim.applied().vx, 0.5 - 1.0 * kDt, 1e-9);
  for (int i = 0; i < 200; ++i) lim.Update(last + 0.3 + i * kDt, kDt);
  EXPECT_DOUBLE_EQ(lim.applied().vx, 0.0);
  EXPECT_DOUBLE_EQ(lim.applied().wz, 0.0);
}

TEST(Robot, DrivesAtCommandedSpeedInFreeSpace) {
  PhysicsWorld world(Room());
  Robot robot(world, DingoConfig(BaseType::kDingoD), {0, 0, M_PI / 2});
  double t = 0.0;
  for (int i = 0; i < 800; ++i, t += kDt) {  // 4 s at 0.5 m/s (0.5 s ramp)
    robot.Command({0.5, 0.3, 0}, t);
    robot.ApplyControl(t, kDt);
    world.Step(kDt);
  }
  // Ramp covers 0.125 m, then 3.5 s at 0.5 m/s: 1.875 m straight ahead (+y).
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-3);
  EXPECT_NEAR(robot.pose().y, 1.875, 5e-3);
  EXPECT_NEAR(robot.velocity().vx, 0.5, 1e-4);
  EXPECT_NEAR(robot.velocity().vy, 0.0, 1e-4);
  EXPECT_EQ(world.contacts().static_begun, 0);
}

TEST(Robot, TurnsInPlaceAtYawLimit) {
  PhysicsWorld world(Room());
  Robot robot(world, DingoConfig(BaseType::kDingoD), {0, 0, 0});
  double t = 0.0;
  for (int i = 0; i < 200; ++i, t += kDt) {  // 1 s: ramp to 2 rad/s at 2 rad/s² covers 1 rad
    robot.Command({0, 0, 10.0}, t);
    robot.ApplyControl(t, kDt);
    world.Step(kDt);
  }
  EXPECT_NEAR(robot.pose().theta, 1.0, 0.02);
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-4);
}

TEST(Robot, HolonomicBaseMovesSideways) {
  PhysicsWorld world(Room());
  Robot robot(world, DingoConfig(BaseType::kDingoO), {0, 0, 0});
  double t = 0.0;
  for (int i = 0; i < 400; ++i, t += kDt) {
    robot.Command({0, 0.4, 0}, t);
    robot.ApplyControl(t, kDt);
    world.Step(kDt);
  }
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-3);
  EXPECT_NEAR(robot.pose().y, 0.4 * 2.0 - 0.08, 5e-3);  // 0.4 s ramp loses 0.08 m
}

TEST(Robot, WallStopsTheRobot) {
  PhysicsWorld world(Room(2.0));
  Robot robot(world, DingoConfig(BaseType::kDingoD), {0, 0, 0});
  double t = 0.0;
  for (int i = 0; i < 1600; ++i, t += kDt) {  // 8 s at 1 m/s would carry it 7.5 m
    robot.Command({1.0, 0, 0}, t);
    robot.ApplyControl(t, kDt);
    world.Step(kDt);
  }
  const double front = robot.pose().x + 0.552 / 2;
  EXPECT_LT(front, 2.0 + 0.01);
  EXPECT_GT(front, 2.0 - 0.03);
  EXPECT_EQ(world.contacts().static_begun, 1);
  EXPECT_EQ(world.contacts().touching_now, 1);
}

}  // namespace
}  // namespace mwf::sim
