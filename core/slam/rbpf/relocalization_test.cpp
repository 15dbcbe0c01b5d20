#include "core/slam/rbpf/relocalization.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/rbpf/sim_room_testing.hpp"

namespace mwf::slam::rbpf {
namespace {

// Far outside the climb's reach (0.9 m and 1.4 rad off), the search finds the pose, at the paper's
// 0.02 m and at GMapping's 0.05 m.
TEST(Relocalize, FindsAPoseFarOutsideTheClimbsReach) {
  for (const double res : {0.02, 0.05}) {
    const testing::RoomMatchCase room = testing::MakeRoomMatchCase(res);
    const ScanMatcher matcher{MatcherConfig{}};
    const Pose2 guess{room.truth.x + 0.7, room.truth.y - 0.55, room.truth.theta - 1.4};
    EXPECT_GT(std::hypot(matcher.Optimize(room.map, guess, room.beams).laser_pose.x - room.truth.x,
                         matcher.Optimize(room.map, guess, room.beams).laser_pose.y - room.truth.y),
              0.3)
        << "the climb alone should not reach the pose";
    RelocalizationWindow w;
    w.half_xy_m = 1.5;
    w.half_theta_rad = M_PI;
    const RelocalizationResult r = Relocalize(matcher, room.map, guess, room.beams, w);
    EXPECT_TRUE(r.moved) << res;
    EXPECT_NEAR(r.laser_pose.x, room.truth.x, 0.03) << res;
    EXPECT_NEAR(r.laser_pose.y, room.truth.y, 0.03) << res;
    EXPECT_NEAR(WrapAngle(r.laser_pose.theta - room.truth.theta), 0.0, 0.01) << res;
    EXPECT_GT(r.grid_evaluations, 0);
  }
}

// From the true pose nothing better is found: the result is the climb from the guess.
TEST(Relocalize, KeepsTheGuessWhenItIsRight) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase(0.05);
  const ScanMatcher matcher{MatcherConfig{}};
  RelocalizationWindow w;
  w.half_xy_m = 1.0;
  w.half_theta_rad = 0.9;
  const RelocalizationResult r = Relocalize(matcher, room.map, room.truth, room.beams, w);
  const MatchResult climb = matcher.Optimize(room.map, room.truth, room.beams);
  EXPECT_FALSE(r.moved);
  EXPECT_EQ(r.laser_pose.x, climb.laser_pose.x);
  EXPECT_EQ(r.laser_pose.y, climb.laser_pose.y);
  EXPECT_EQ(r.score, climb.score);
}

// The grid scored on 1, 2, 3 or 5 threads gives the same result bit for bit: far off (the search
// moves the pose) and where most of the window scores nothing (ties broken by grid order).
TEST(Relocalize, ResultDoesNotDependOnTheThreadCount) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase(0.05);
  const ScanMatcher matcher{MatcherConfig{}};
  RelocalizationWindow w;
  w.half_xy_m = 1.5;
  w.half_theta_rad = M_PI;
  for (const Pose2& guess : {Pose2{room.truth.x + 0.7, room.truth.y - 0.55, room.truth.theta - 1.4},
                             Pose2{room.truth.x + 30.0, room.truth.y, room.truth.theta}}) {
    const RelocalizationResult one = Relocalize(matcher, room.map, guess, room.beams, w, 1);
    for (int threads : {2, 3, 5}) {
      const RelocalizationResult r = Relocalize(matcher, room.map, guess, room.beams, w, threads);
      EXPECT_EQ(r.laser_pose.x, one.laser_pose.x) << threads;
      EXPECT_EQ(r.laser_pose.y, one.laser_pose.y) << threads;
      EXPECT_EQ(r.laser_pose.theta, one.laser_pose.theta) << threads;
      EXPECT_EQ(r.score, one.score) << threads;
      EXPECT_EQ(r.moved, one.moved) << threads;
      EXPECT_EQ(r.grid_evaluations, one.grid_evaluations) << threads;
    }
  }
}

// With no window, or no beams, only the climb from the guess is done.
TEST(Relocalize, EmptyWindowOrScanIsTheClimb) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase(0.05);
  const ScanMatcher matcher{MatcherConfig{}};
  RelocalizationWindow w;
  const RelocalizationResult none = Relocalize(matcher, room.map, room.truth, MatchBeams{}, w);
  EXPECT_FALSE(none.moved);
  EXPECT_EQ(none.grid_evaluations, 0);
  w.step_xy_m = 0.0;
  EXPECT_EQ(Relocalize(matcher, room.map, room.truth, room.beams, w).grid_evaluations, 0);
}

}  // namespace
}  // namespace mwf::slam::rbpf
