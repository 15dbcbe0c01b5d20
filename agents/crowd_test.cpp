#include "agents/crowd.hpp"

#include <gtest/gtest.h>

namespace mwf::agents {
namespace {

PersonSpec Straight(const std::string& name, Role role, double x0, double x1) {
  PersonSpec s;
  s.name = name;
  s.role = role;
  s.start = {x0, 0.0, 0.0};
  s.route = {{{x1, 0.0}, 0.0, 0.0}};
  return s;
}

TEST(Crowd, LeaderWaitsWhileTheRobotLagsAndResumes) {
  Crowd c({Straight("leader", Role::kLeader, 1.7, 30.0)}, Rng(1, "crowd"));
  Pose2 robot{0, 0, 0};
  double t = 0.0;
  for (; t < 20.0; t += 0.01) c.Step(t, 0.01, robot);  // robot stands still
  const auto& p = c.States()[0];
  EXPECT_FALSE(p.walking);
  EXPECT_GT(p.position.x(), 2.5);
  EXPECT_LT(p.position.x(), 2.5 + 1.0 * 1.0 / (2 * 0.5) + 0.05);  // stopped within braking distance
  const Eigen::Vector2d l0 = p.legs[0].center, l1 = p.legs[1].center;
  for (int i = 0; i < 100; ++i, t += 0.01) c.Step(t, 0.01, robot);
  EXPECT_EQ(c.States()[0].legs[0].center, l0);
  EXPECT_EQ(c.States()[0].legs[1].center, l1);
  // Robot at 2.0 m behind: still waiting (hysteresis); at 1.5 m: resumes.
  robot.x = c.States()[0].position.x() - 2.0;
  for (int i = 0; i < 100; ++i, t += 0.01) c.Step(t, 0.01, robot);
  EXPECT_FALSE(c.States()[0].walking);
  robot.x = c.States()[0].position.x() - 1.5;
  for (int i = 0; i < 100; ++i, t += 0.01) c.Step(t, 0.01, robot);
  EXPECT_TRUE(c.States()[0].walking);
  EXPECT_GT(c.States()[0].velocity.x(), 0.1);
}

TEST(Crowd, BystanderStartsOnRobotTrigger) {
  PersonSpec b = Straight("bystander", Role::kBystander, 10.0, 0.0);
  b.start.theta = M_PI;
  b.route[0].position = {10.0, -5.0};
  b.trigger.use_robot_point = true;
  b.trigger.robot_point = {5.0, 0.0};
  b.trigger.robot_within_m = 1.0;
  Crowd c({b}, Rng(1, "crowd"));
  double t = 0.0;
  for (; t < 5.0; t += 0.01) c.Step(t, 0.01, {0, 0, 0});
  EXPECT_EQ(c.States()[0].position, Eigen::Vector2d(10.0, 0.0));
  for (; t < 10.0; t += 0.01) c.Step(t, 0.01, {4.5, 0, 0});
  EXPECT_LT(c.States()[0].position.y(), -2.0);
  EXPECT_EQ(c.States()[0].id, 1);
}

TEST(Crowd, YieldsToTheRobotAhead) {
  Crowd c({Straight("walker", Role::kWalker, 0.0, 10.0)}, Rng(1, "crowd"));
  double t = 0.0;
  for (; t < 10.0; t += 0.01) c.Step(t, 0.01, {4.0, 0.0, M_PI});
  EXPECT_LT(c.States()[0].position.x(), 4.0 - 0.85);
  EXPECT_GT(c.States()[0].position.x(), 4.0 - 1.2);
  EXPECT_FALSE(c.States()[0].walking);
}

TEST(Crowd, DeterministicPerSeed) {
  const std::vector<PersonSpec> specs = {Straight("a", Role::kWalker, 0, 20), Straight("b", Role::kWalker, 0, 20)};
  Crowd c1(specs, Rng(7, "crowd")), c2(specs, Rng(7, "crowd")), c3(specs, Rng(8, "crowd"));
  bool differs = false;
  for (double t = 0; t < 8.0; t += 0.025) {
    c1.Step(t, 0.025, {-50, 0, 0});
    c2.Step(t, 0.025, {-50, 0, 0});
    c3.Step(t, 0.025, {-50, 0, 0});
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 2; ++k) {
        ASSERT_EQ(c1.States()[i].legs[k].center, c2.States()[i].legs[k].center);
        differs |= c1.States()[i].legs[k].center != c3.States()[i].legs[k].center;
      }
  }
  EXPECT_TRUE(differs);
  // Same body motion, different cadence: persons a and b differ in their legs.
  EXPECT_EQ(c1.States()[0].position, c1.States()[1].position);
}

}  // namespace
}  // namespace mwf::agents
