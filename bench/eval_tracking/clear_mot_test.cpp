#include "bench/eval_tracking/clear_mot.hpp"

#include <gtest/gtest.h>

#include <limits>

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

TEST(ClearMot, HungarianPicksMinimumTotalDistance) {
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
  EXPECT_NE(mot.Result().ToJson().find("\"mota\""), std::string::npos);
}

}  // namespace
}  // namespace mwf::eval_tracking
