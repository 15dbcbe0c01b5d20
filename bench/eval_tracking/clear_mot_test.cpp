#include "bench/eval_tracking/clear_mot.hpp"
#include "bench/eval_tracking/truth_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace mwf::eval_tracking {
namespace {

MotObject O(std::int64_t id, double x, double y) { return {id, {x, y}}; }

TEST(ClearMot, HandMadeSequenceGivesExactCounts) {
  ClearMot mot;
  mot.AddFrame({O(1, 0, 0), O(2, 5, 0)}, {O(10, 0.1, 0), O(20, 5, 0.2)});
  mot.AddFrame({O(1, 0.5, 0), O(2, 5.5, 0)}, {O(10, 0.5, 0.5), O(20, 5.5, 0), O(30, 10, 10)});
  // Hypothesis 20 jumps onto object 1, a new hypothesis 40 takes object 2: two ID switches.
  mot.AddFrame({O(1, 1, 0), O(2, 6, 0)}, {O(20, 1, 0.1), O(40, 6, 0)});
  // Object 3 has no hypothesis within 0.75 m: a miss; 0.7 m away still matches.
  mot.AddFrame({O(1, 1.5, 0), O(2, 6.5, 0), O(3, 20, 0)}, {O(20, 1.5, 0), O(40, 6.5, 0.7)});
  const ClearMotResult& r = mot.Result();
  EXPECT_EQ(r.frames, 4u);
  EXPECT_EQ(r.ground_truth, 9u);
  EXPECT_EQ(r.matches, 8u);
  EXPECT_EQ(r.misses, 1u);
  EXPECT_EQ(r.false_positives, 1u);
  EXPECT_EQ(r.id_switches, 2u);
  EXPECT_NEAR(r.Mota(), 5.0 / 9.0, 1e-12);
  EXPECT_NEAR(r.Motp(), 1.6 / 8.0, 1e-12);
}

TEST(ClearMot, KeepsCorrespondenceWhileValid) {
  ClearMot mot;
  mot.AddFrame({O(1, 0, 0)}, {O(10, 0.5, 0)});
  // A closer hypothesis appears, but the old correspondence is still within T: kept.
  mot.AddFrame({O(1, 0, 0)}, {O(10, 0.6, 0), O(20, 0.0, 0)});
  EXPECT_EQ(mot.Result().id_switches, 0u);
  EXPECT_EQ(mot.Result().false_positives, 1u);
  // The old one moves beyond T: the object goes to the other hypothesis, one switch.
  mot.AddFrame({O(1, 0, 0)}, {O(10, 0.8, 0), O(20, 0.0, 0)});
  EXPECT_EQ(mot.Result().id_switches, 1u);
  EXPECT_EQ(mot.Result().false_positives, 2u);
  EXPECT_NEAR(mot.Result().Motp(), (0.5 + 0.6 + 0.0) / 3.0, 1e-12);
}

TEST(ClearMot, MunkresPicksMinimumTotalDistance) {
  ClearMot mot;
  // Greedy nearest would pair (1, 10) at 0.1 and leave object 2 unmatched (0.8 > T).
  mot.AddFrame({O(1, 0, 0), O(2, 0.7, 0)}, {O(10, 0.1, 0), O(20, -0.5, 0)});
  EXPECT_EQ(mot.Result().matches, 2u);
  EXPECT_EQ(mot.Result().misses, 0u);
  EXPECT_NEAR(mot.Result().distance_sum_m, 0.5 + 0.6, 1e-12);
}

TEST(ClearMot, SparseTruthRemembersAcrossSkippedFramesAndCountsMisses) {
  ClearMot mot;
  mot.AddFrame({O(7, 1, 1)}, {O(3, 1, 1)});
  // Frames without annotation are simply not added; the track has the same id later: no switch.
  mot.AddFrame({O(7, 3, 1)}, {O(3, 3.1, 1)});
  EXPECT_EQ(mot.Result().id_switches, 0u);
  mot.AddFrame({O(7, 4, 1)}, {});  // annotated, no track near: a miss
  mot.AddFrame({O(7, 5, 1)}, {O(4, 5, 1)});  // re-acquired under a new id after the gap: a switch
  EXPECT_EQ(mot.Result().misses, 1u);
  EXPECT_EQ(mot.Result().id_switches, 1u);
  EXPECT_NEAR(mot.Result().Mota(), 1.0 - 2.0 / 4.0, 1e-12);
}

TEST(ClearMot, EmptyAndBadInput) {
  ClearMot mot;
  EXPECT_EQ(mot.Result().Mota(), 1.0);
  EXPECT_EQ(mot.Result().Motp(), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mot.AddFrame({O(1, nan, 0)}, {O(2, 0, nan)});
  EXPECT_EQ(mot.Result().ground_truth, 0u);
  EXPECT_THROW(mot.AddFrame({O(1, 0, 0), O(1, 1, 0)}, {}), std::invalid_argument);
  EXPECT_EQ(mot.Result().ToJson().at("mota"), 1.0);
  EXPECT_EQ(mot.Result().ToJson().at("ground_truth"), 0u);
}

// The rules of clear_mot.py (leg_tracker_benchmarks), one test each; see clear_mot.hpp.

TEST(ClearMotProtocol, HypothesesInAFrameWithoutTruthAreFalsePositives) {
  ClearMot mot;
  const std::vector<MotEvent> e = mot.AddFrame({}, {O(10, 1, 1), O(11, 2, 2)});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, MotEventKind::kFalsePositive);
  EXPECT_EQ(e[1].hypothesis.id, 11);
  EXPECT_EQ(mot.Result().frames, 1u);
  EXPECT_EQ(mot.Result().ground_truth, 0u);
  EXPECT_EQ(mot.Result().false_positives, 2u);
  mot.AddFrame({O(1, 0, 0)}, {});
  EXPECT_NEAR(mot.Result().Mota(), 1.0 - 3.0 / 1.0, 1e-12);
}

TEST(ClearMotProtocol, MatchNeedsDistanceStrictlyBelowThreshold) {
  ClearMot mot;  // T = 0.75 (exact in binary)
  std::vector<MotEvent> e = mot.AddFrame({O(1, 0, 0)}, {O(10, 0.75, 0)});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, MotEventKind::kMiss);
  EXPECT_EQ(e[1].kind, MotEventKind::kFalsePositive);
  e = mot.AddFrame({O(1, 0, 0)}, {O(10, 0.7499, 0)});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, MotEventKind::kMatch);
  EXPECT_NEAR(e[0].distance_m, 0.7499, 1e-12);
  // A remembered pair exactly T apart is not kept either.
  e = mot.AddFrame({O(1, 0, 0)}, {O(10, 0.75, 0)});
  EXPECT_EQ(e[0].kind, MotEventKind::kMiss);
  EXPECT_EQ(mot.Result().matches, 1u);
}

TEST(ClearMotProtocol, SwitchWhenATrackJumpsToAnotherPerson) {
  ClearMot mot;
  mot.AddFrame({O(1, 0, 0)}, {O(10, 0, 0)});
  // Person 2 was never matched before: only the hypothesis side sees the switch.
  const std::vector<MotEvent> e = mot.AddFrame({O(2, 5, 0)}, {O(10, 5, 0)});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, MotEventKind::kSwitch);
  EXPECT_EQ(mot.Result().id_switches, 1u);
  EXPECT_EQ(mot.Result().correct, 1u);
  EXPECT_EQ(mot.Result().matches, 2u);
}

TEST(ClearMotProtocol, SwitchWhenAPersonIsTakenOverByAnotherTrack) {
  ClearMot mot;
  mot.AddFrame({O(1, 0, 0)}, {O(10, 0, 0)});
  // Hypothesis 20 is new; person 1 was remembered with 10: the truth side sees the switch.
  const std::vector<MotEvent> e = mot.AddFrame({O(1, 0, 0)}, {O(20, 0.1, 0)});
  EXPECT_EQ(e[0].kind, MotEventKind::kSwitch);
  EXPECT_EQ(mot.Result().id_switches, 1u);
}

TEST(ClearMotProtocol, APairIsForgottenOnlyWhenOneSideIsMatchedElsewhere) {
  ClearMot mot;
  mot.AddFrame({O(1, 0, 0)}, {O(10, 0, 0)});
  mot.AddFrame({O(2, 5, 0)}, {O(10, 5, 0)});  // 10 jumps to 2 (switch): the pair 10-1 is forgotten
  // Person 1 is now free in the memory: a new track 20 on it is a correct assignment.
  EXPECT_EQ(mot.AddFrame({O(1, 0, 0)}, {O(20, 0, 0)})[0].kind, MotEventKind::kMatch);
  EXPECT_EQ(mot.Result().id_switches, 1u);
  // The memory outlives frames where the pair is absent: 20-1 is kept (0.6 m) against 30 at 0 m.
  mot.AddFrame({}, {O(20, 9, 9)});  // a frame without truth: 20 is a false positive there
  const std::vector<MotEvent> e = mot.AddFrame({O(1, 0, 0)}, {O(20, 0.6, 0), O(30, 0, 0)});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, MotEventKind::kMatch);
  EXPECT_EQ(e[0].hypothesis.id, 20);
  EXPECT_EQ(e[1].kind, MotEventKind::kFalsePositive);
  EXPECT_EQ(mot.Result().id_switches, 1u);
  EXPECT_EQ(mot.Result().false_positives, 2u);
}

TEST(ClearMotProtocol, MunkresOnPlainDistancesThenThreshold) {
  ClearMot mot;
  // d(1,10) = 0.7, d(2,20) = 0.7 but d(1,20) = 0.5, d(2,10) = 0.8: the least total distance (1.3)
  // pairs 1-20 and 2-10, and 2-10 is not < T: one match, one miss, one FP (a gated assignment
  // would have made two matches).
  const double y = std::sqrt(0.49 - 0.5375 * 0.5375);
  const std::vector<MotEvent> e = mot.AddFrame({O(1, 0, 0), O(2, -0.0375, y)}, {O(10, -0.7, 0), O(20, 0.5, 0)});
  EXPECT_EQ(mot.Result().matches, 1u);
  EXPECT_EQ(mot.Result().misses, 1u);
  EXPECT_EQ(mot.Result().false_positives, 1u);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].truth.id, 1);
  EXPECT_EQ(e[0].hypothesis.id, 20);
}

TEST(TruthFrames, TwoPeopleOnOneScanAreOneFrame) {
  // Two header-less messages after scan 3, one after scan 4, one before any scan.
  const std::vector<TruthMessage> msgs = {
      {-1, std::nullopt, {O(9, 0, 0)}}, {3, std::nullopt, {O(1, 1, 0)}}, {3, std::nullopt, {O(2, 2, 0)}},
      {4, std::nullopt, {O(1, 1.1, 0)}}};
  const TruthPerScan g = GroupTruthByScan(msgs, {0.0, 0.1, 0.2, 0.3, 0.4, 0.5});
  ASSERT_EQ(g.people.size(), 6u);
  EXPECT_EQ(g.unmatched, 1u);
  ASSERT_EQ(g.people[3].size(), 2u);
  EXPECT_EQ(g.people[3][1].id, 2);
  EXPECT_EQ(g.people[4].size(), 1u);
  EXPECT_TRUE(g.people[5].empty());
  // Scored as one frame: one track on person 1 gives one match and one miss, no false positive.
  ClearMot mot;
  mot.AddFrame(g.people[3], {O(10, 1, 0)});
  EXPECT_EQ(mot.Result().frames, 1u);
  EXPECT_EQ(mot.Result().ground_truth, 2u);
  EXPECT_EQ(mot.Result().misses, 1u);
  EXPECT_EQ(mot.Result().false_positives, 0u);
  // Stamped messages go to the nearest scan; an id twice in one scan is an error naming it.
  EXPECT_EQ(GroupTruthByScan({{0, 0.29, {O(1, 0, 0)}}}, {0.0, 0.1, 0.2, 0.3}).people[3].size(), 1u);
  try {
    GroupTruthByScan({msgs[1], msgs[1]}, {0.0, 0.1, 0.2, 0.3});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("person id 1 annotated twice for scan 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mwf::eval_tracking
