#include "core/follow/target_selector.hpp"

#include <gtest/gtest.h>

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
  const auto t = s.Update(0.1, Pose2{}, {P(1, 2.5, 0.0), P(7, 1.0, 0.0)});
  EXPECT_EQ(t->id, 1u);
}

TEST(TargetSelector, ReacquiresOnlyNearPrediction) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});  // walking +x at 1 m/s
  EXPECT_FALSE(s.Update(0.5, Pose2{}, {P(9, 1.0, 1.5)}));  // far from the prediction (2.5, 0)
  EXPECT_EQ(s.state(), TargetState::kLost);
  EXPECT_NEAR(s.PredictedPosition(1.0).x(), 3.0, 1e-12);
  const auto t = s.Update(1.0, Pose2{}, {P(9, 1.0, 1.5), P(12, 3.2, 0.1)});  // new track near (3, 0)
  ASSERT_TRUE(t);
  EXPECT_EQ(t->id, 12u);
  EXPECT_EQ(s.reacquisitions(), 1);
  EXPECT_NE(s.event().find("re-acquired"), std::string::npos);
}

TEST(TargetSelector, NeverTakesAPersonTrackedBeforeTheLoss) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0), P(5, 4.0, 0.5)});  // target and a bystander
  EXPECT_FALSE(s.Update(0.1, Pose2{}, {P(5, 4.0, 0.5)}));
  // The bystander stands right at the prediction, but it was tracked before: not taken.
  EXPECT_FALSE(s.Update(2.0, Pose2{}, {P(5, 4.0, 0.0)}));
  EXPECT_EQ(s.Update(2.1, Pose2{}, {P(5, 4.0, 0.0), P(6, 4.2, 0.1)})->id, 6u);
}

TEST(TargetSelector, RejectsNewTrackWalkingAgainstTheTarget) {
  TargetSelector s;
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});  // walking +x
  s.Update(0.1, Pose2{}, {});
  EXPECT_FALSE(s.Update(0.6, Pose2{}, {P(2, 2.6, 0.0, -0.9, 0.0)}));  // at the prediction, walking -x
  EXPECT_EQ(s.Update(0.7, Pose2{}, {P(2, 2.5, 0.0, -0.9, 0.0), P(3, 2.8, 0.1, 0.0, 0.0)})->id, 3u);  // standing
}

TEST(TargetSelector, AfterTimeoutOnlyNearLastSeen) {
  TargetSelectorConfig c;
  c.reacquire_timeout_s = 2.0;
  TargetSelector s(c);
  s.Update(0.0, Pose2{}, {P(1, 2.0, 0.0, 1.0, 0.0)});
  s.Update(0.1, Pose2{}, {});
  // Past the time limit a person at the old prediction is not taken; one at the last-seen spot is.
  EXPECT_FALSE(s.Update(5.0, Pose2{}, {P(4, 5.5, 0.0)}));
  EXPECT_EQ(s.Update(5.1, Pose2{}, {P(5, 2.1, 0.1)})->id, 5u);
}

}  // namespace
}  // namespace mwf::follow
