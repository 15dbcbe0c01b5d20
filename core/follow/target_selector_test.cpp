#include "core/follow/target_selector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf::follow {
namespace {

PersonTrack P(std::uint32_t id, double x, double y, double vx = 0.0, double vy = 0.0) {
  PersonTrack p;
  p.id = id;
  p.position = {x, y};
  p.velocity = {vx, vy};
  return p;
}

TEST(TargetSelector, ClosestInFrontIgnoresPeopleBehind) {
  TargetSelector s;
  const auto t = s.Update(0.0, Pose2{}, {P(1, -0.8, 0.0), P(2, 2.0, 0.3), P(3, 3.0, 0.0)});
  ASSERT_TRUE(t);
  EXPECT_EQ(t->id, 2u);
  EXPECT_EQ(s.state(), TargetState::kTracking);
}

TEST(TargetSelector, ClosestModeAndGivenPosition) {
  TargetSelectorConfig c;
  c.mode = SelectionMode::kClosest;
  TargetSelector s(c);
  EXPECT_EQ(s.Update(0.0, Pose2{}, {P(1, -0.8, 0.0), P(2, 2.0, 0.3)})->id, 1u);
  c.mode = SelectionMode::kGivenPosition;
  c.given_position = {3.0, 0.1};
  TargetSelector g(c);
  EXPECT_EQ(g.Update(0.0, Pose2{}, {P(1, -0.8, 0.0), P(2, 2.0, 0.3), P(3, 3.0, 0.0)})->id, 3u);
  TargetSelector none(c);
  EXPECT_FALSE(none.Update(0.0, Pose2{}, {P(1, -0.8, 0.0)}));
  EXPECT_EQ(none.state(), TargetState::kNone);
}

TEST(TargetSelector, KeepsIdEvenWhenAnotherPersonIsCloser) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0)});
  s.Update(1.1, Pose2{}, {P(1, 2.2, 0.0)});  // past select_settle_s: the choice is final
  const auto t = s.Update(1.2, Pose2{}, {P(1, 2.5, 0.0), P(7, 1.0, 0.0)});
  EXPECT_EQ(t->id, 1u);
}

// Two people set off together in front of the robot; the farther one is confirmed first (0.2 s
// earlier, as in a paper-style 2-people start). Within select_settle_s the closer one is chosen.
TEST(TargetSelector, ChoosesTheCloserPersonConfirmedJustAfterTheFirstChoice) {
  TargetSelector s;
  EXPECT_EQ(s.Update(2.15, Pose2{}, {P(1, 3.05, 0.54)})->id, 1u);
  const auto t = s.Update(2.35, Pose2{}, {P(1, 3.10, 0.54), P(2, 2.31, 0.0)});
  ASSERT_TRUE(t);
  EXPECT_EQ(t->id, 2u);
  EXPECT_NE(s.event().find("instead of 1"), std::string::npos) << s.event();
  // Settled: the first person, now closer, does not take the target back.
  EXPECT_EQ(s.Update(3.0, Pose2{}, {P(1, 1.5, 0.3), P(2, 2.4, 0.0)})->id, 2u);
}

TEST(TargetSelector, SettlingNeverTakesAPersonTrackedAtTheChoiceOrOneBehind) {
  TargetSelector s;
  // Person 3 is closer but behind the robot, person 2 was tracked at the choice (then farther).
  EXPECT_EQ(s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0), P(2, 2.6, 0.5)})->id, 1u);
  EXPECT_EQ(s.Update(0.3, Pose2{}, {P(1, 2.1, 0.0), P(2, 1.2, 0.5), P(3, -0.8, 0.0)})->id, 1u);
  // With select_settle_s = 0 the first choice is kept even against a new, closer person.
  TargetSelectorConfig c;
  c.select_settle_s = 0.0;
  TargetSelector first(c);
  first.Update(0.0, Pose2{}, {P(1, 3.0, 0.5)});
  EXPECT_EQ(first.Update(0.2, Pose2{}, {P(1, 3.0, 0.5), P(2, 2.0, 0.0)})->id, 1u);
}

TEST(TargetSelector, ReacquiresOnlyNearPrediction) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});  // walking +x at 1 m/s
  EXPECT_FALSE(s.Update(0.5, Pose2{}, {P(9, 1.0, 1.5)}));  // far from the prediction (2.5, 0)
  EXPECT_EQ(s.state(), TargetState::kLost);
  EXPECT_NEAR(s.PredictedPosition(1.0).x(), 3.0, 1e-12);
  EXPECT_FALSE(s.Update(0.7, Pose2{}, {P(9, 1.0, 1.5), P(12, 3.0, 0.1, 1.0, 0.0)}));  // new track: too young yet
  const auto t = s.Update(1.0, Pose2{}, {P(9, 1.0, 1.5), P(12, 3.2, 0.1, 1.0, 0.0)});  // new track near (3, 0)
  ASSERT_TRUE(t);
  EXPECT_EQ(t->id, 12u);
  EXPECT_EQ(s.reacquisitions(), 1);
  EXPECT_NE(s.event().find("re-acquired"), std::string::npos);
}

TEST(TargetSelector, NeverTakesAPersonTrackedBeforeTheLoss) {
  TargetSelector s;
  for (int k = 0; k <= 20; ++k)  // target (walking +x) and a bystander, both tracked for 2 s
    s.Update(0.1 * k, Pose2{}, {P(1, 2.0 + 0.1 * k, 0.0, 1.0, 0.0), P(5, 6.0, 0.5)});
  EXPECT_FALSE(s.Update(2.1, Pose2{}, {P(5, 6.0, 0.5)}));
  // The bystander stands right at the prediction, but it was tracked long before: not taken.
  EXPECT_FALSE(s.Update(3.0, Pose2{}, {P(5, 5.0, 0.0)}));
  EXPECT_FALSE(s.Update(3.1, Pose2{}, {P(5, 5.0, 0.0), P(6, 5.2, 0.1)}));
  EXPECT_FALSE(s.Update(3.5, Pose2{}, {P(5, 5.0, 0.0), P(6, 5.2, 0.1)}));  // standing: heading unknown
  EXPECT_EQ(s.Update(4.2, Pose2{}, {P(5, 5.0, 0.0), P(6, 5.2, 0.1)})->id, 6u);
}

TEST(TargetSelector, TrackStartedJustBeforeTheLossMayBeTheTargetsNewTrack) {
  // The target's track lingers on a ghost (stuck, slow) while its real legs start a new track 0.5 s
  // before the old one is dropped: the new one is taken.
  TargetSelector s;
  for (int k = 0; k <= 10; ++k) s.Update(0.1 * k, Pose2{}, {P(1, 2.0 + 0.1 * k, 0.0, 1.0, 0.0)});
  for (int k = 11; k <= 15; ++k) s.Update(0.1 * k, Pose2{}, {P(1, 3.0, 0.0, 0.05, 0.0), P(7, 3.1 + 0.1 * (k - 11), 0.1, 0.9, 0.0)});
  const auto t = s.Update(1.6, Pose2{}, {P(7, 3.6, 0.1, 0.9, 0.0)});
  ASSERT_TRUE(t);
  EXPECT_EQ(t->id, 7u);
  EXPECT_EQ(s.reacquisitions(), 1);
}

TEST(TargetSelector, RejectsNewTrackWalkingAgainstTheTarget) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});  // walking +x
  s.Update(0.1, Pose2{}, {});
  EXPECT_FALSE(s.Update(0.6, Pose2{}, {P(2, 2.6, 0.0, -0.9, 0.0)}));  // at the prediction, walking -x
  EXPECT_FALSE(s.Update(0.7, Pose2{}, {P(2, 2.5, 0.0, -0.9, 0.0), P(3, 2.8, 0.1, 0.0, 0.0)}));
  EXPECT_EQ(s.Update(1.8, Pose2{}, {P(2, 1.6, 0.0, -0.9, 0.0), P(3, 2.8, 0.1, 0.0, 0.0)})->id, 3u);  // standing, 1.1 s
}

TEST(TargetSelector, NewTrackIsTakenOnlyOnceItsHeadingIsKnown) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});  // walking +x
  s.Update(0.1, Pose2{}, {});
  // A track just started near the prediction, still slow: too young to judge, not taken yet...
  EXPECT_FALSE(s.Update(0.5, Pose2{}, {P(2, 2.5, 0.0, -0.1, 0.0)}));
  // ...and 0.3 s later its velocity shows it walks against the target: never taken.
  EXPECT_FALSE(s.Update(0.8, Pose2{}, {P(2, 2.3, 0.0, -0.7, 0.0)}));
  EXPECT_FALSE(s.Update(0.9, Pose2{}, {P(2, 2.2, 0.0, -0.8, 0.0), P(3, 2.9, 0.0, 0.9, 0.0)}));
  EXPECT_EQ(s.Update(1.3, Pose2{}, {P(2, 2.0, 0.0, -0.8, 0.0), P(3, 3.1, 0.0, 0.9, 0.0)})->id, 3u);
}

TEST(TargetSelector, SlowTrackDriftingAgainstTheTargetIsNeverTaken) {
  // A bystander's one-legged track drifts towards the robot at 0.17 m/s: too slow and too short a
  // path for a heading, yet against the lost target's; past unknown_heading_age_s it stays rejected,
  // while a standing person there would be taken.
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});  // walking +x
  s.Update(0.1, Pose2{}, {});
  EXPECT_FALSE(s.Update(0.2, Pose2{}, {P(2, 2.6, 0.0, -0.17, 0.0)}));
  EXPECT_FALSE(s.Update(1.4, Pose2{}, {P(2, 2.4, 0.0, -0.17, 0.0)}));
  EXPECT_FALSE(s.Update(1.6, Pose2{}, {P(2, 2.37, 0.0, -0.17, 0.0), P(3, 2.6, 0.1, 0.0, 0.0)}));
  EXPECT_EQ(s.Update(2.7, Pose2{}, {P(2, 2.2, 0.0, -0.17, 0.0), P(3, 2.6, 0.1, 0.0, 0.0)})->id, 3u);
}

TEST(TargetSelector, HeadingAtTheLossComesFromTheRecentPathWhenTheLastVelocityIsStale) {
  // The target walked +y for a second, then its track stuck (velocity ~0) before it was lost.
  TargetSelector s;
  for (int k = 0; k <= 10; ++k) s.Update(0.1 * k, Pose2{}, {P(1, 2.0, 0.08 * k, 0.0, 0.8)});
  for (int k = 11; k <= 15; ++k) s.Update(0.1 * k, Pose2{}, {P(1, 2.0, 0.8, 0.0, 0.01)});
  EXPECT_FALSE(s.Update(1.6, Pose2{}, {}));
  const auto region = s.ReacquireRegion(3.6);  // 2.1 s lost: the path runs 3.15 m up +y
  EXPECT_NEAR(region->to.x(), 2.0, 1e-9);
  EXPECT_NEAR(region->to.y(), 0.8 + 1.5 * 2.1, 1e-9);  // last seen at 1.5 s
  // A new track walking -y (towards where the target came from) is never taken.
  EXPECT_FALSE(s.Update(3.6, Pose2{}, {P(2, 2.1, 3.0, 0.0, -0.8)}));
  EXPECT_FALSE(s.Update(4.0, Pose2{}, {P(2, 2.1, 2.7, 0.0, -0.8)}));
}

TEST(TargetSelector, TargetThatStoppedOutOfSightIsInsideThePredictedPath) {
  // Lost walking +x at 1 m/s from (2, 0); it stopped at (3.2, 0.1) while the prediction ran on.
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});
  EXPECT_FALSE(s.Update(0.1, Pose2{}, {}));
  const auto region = s.ReacquireRegion(3.5);
  ASSERT_TRUE(region);
  EXPECT_NEAR(region->to.x(), 2.0 + 1.5 * 3.0, 1e-12);  // a brisk walker's reach, capped at the 3 s horizon
  EXPECT_NEAR(region->radius_m, 0.8 + 0.3 * 3.5, 1e-12);
  EXPECT_FALSE(s.Update(3.5, Pose2{}, {P(4, 3.2, 0.1)}));
  EXPECT_FALSE(s.Update(3.9, Pose2{}, {P(4, 3.2, 0.1)}));  // standing: taken once 1 s old
  EXPECT_EQ(s.Update(4.6, Pose2{}, {P(4, 3.2, 0.1)})->id, 4u);
  EXPECT_FALSE(s.ReacquireRegion(4.7));  // tracking again: no region
}

TEST(TargetSelector, BeforeAChoiceTheSelectionZoneIsTheStartRegion) {
  // Robot at (1, 1) facing +y: the front wedge of ±60° out to 4 m.
  TargetSelector s;
  const Pose2 robot{1.0, 1.0, M_PI / 2};
  EXPECT_FALSE(s.ExpectedRegion(0.0, robot));  // no update yet
  EXPECT_FALSE(s.Update(0.0, robot, {}));
  EXPECT_FALSE(s.ExpectedRegion(1.9, robot));  // people who walk off are chosen by δ first
  const auto region = s.ExpectedRegion(2.0, robot);
  ASSERT_TRUE(region);
  EXPECT_TRUE(region->Contains({1.0, 3.0}));    // 2 m ahead
  EXPECT_TRUE(region->Contains({2.5, 2.0}));    // 56° off the heading, 1.8 m away
  EXPECT_FALSE(region->Contains({2.5, 1.5}));   // 72° off
  EXPECT_FALSE(region->Contains({1.0, -1.0}));  // behind
  EXPECT_FALSE(region->Contains({1.0, 5.5}));   // beyond max_select_range_m
  // Once a target is chosen there is none; when it is lost, the re-acquisition region instead.
  s.Update(2.5, robot, {P(1, 1.0, 3.0)});
  EXPECT_FALSE(s.ExpectedRegion(2.6, robot));
  s.Update(2.7, robot, {});
  ASSERT_TRUE(s.ExpectedRegion(3.0, robot));
  EXPECT_EQ(s.ExpectedRegion(3.0, robot)->from, s.ReacquireRegion(3.0)->from);
  // Other selection modes, and switched off.
  TargetSelectorConfig c;
  c.mode = SelectionMode::kGivenPosition;
  c.given_position = {5.0, 0.0};
  c.start_standing_after_s = 0.0;
  TargetSelector g(c);
  g.Update(0.0, robot, {});
  const auto given = g.StartRegion(0.0, robot);
  ASSERT_TRUE(given);
  EXPECT_TRUE(given->Contains({5.5, 0.5}));
  EXPECT_FALSE(given->Contains({1.0, 3.0}));
  c.mode = SelectionMode::kClosest;
  TargetSelector any(c);
  any.Update(0.0, robot, {});
  EXPECT_TRUE(any.StartRegion(0.0, robot)->Contains({1.0, -1.0}));  // behind is fine here
  c.start_standing = false;
  TargetSelector off(c);
  off.Update(0.0, robot, {});
  EXPECT_FALSE(off.ExpectedRegion(5.0, robot));
}

TEST(TargetSelector, AfterTimeoutTheGateStopsGrowing) {
  TargetSelectorConfig c;
  c.reacquire_timeout_s = 2.0;
  TargetSelector s(c);
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});
  s.Update(0.1, Pose2{}, {});
  EXPECT_NEAR(s.ReacquireRegion(50.0)->radius_m, 0.8 + 0.3 * 2.0, 1e-12);
  // 1.5 m beside the path is outside the frozen 1.4 m gate however long the target stays lost.
  EXPECT_FALSE(s.Update(50.0, Pose2{}, {P(4, 3.5, 1.5)}));
  EXPECT_FALSE(s.Update(50.1, Pose2{}, {P(5, 2.1, 0.1)}));
  EXPECT_EQ(s.Update(51.2, Pose2{}, {P(5, 2.1, 0.1)})->id, 5u);
}

}  // namespace
}  // namespace mwf::follow
