// The initiation and association rules that mwf adds to the paper's (tracker_config.hpp): the
// path-length motion test, weak detections that continue a track, one-legged starts and the
// rate-scaled gate; and that worlds/params/tracker_paper.yaml switches every one of them off.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config/yaml_reader.hpp"
#include "core/tracking/tracker.hpp"

namespace mwf::tracking {
namespace {

constexpr double kDt = 0.025;

TrackerInput Scan(double t, std::vector<LegDetection> legs, std::vector<WeakDetection> weak = {},
                  std::vector<Eigen::Vector2d> statics = {}) {
  TrackerInput in;
  in.stamp_s = t;
  in.legs = std::move(legs);
  in.weak = std::move(weak);
  in.static_points = std::move(statics);
  return in;
}

TrackerConfig PairsOnly() {
  TrackerConfig c;
  c.single_leg_min_confidence = 0.0;
  return c;
}

// A person walking behind the robot at a fixed place of the scan frame (a followed person, no
// odometry): the body stays at (1.5, 0), the legs swing ±0.15 m fore and aft in antiphase at 1 Hz.
std::vector<LegDetection> FollowedLegs(double t) {
  const double swing = 0.15 * std::sin(2.0 * M_PI * t);
  return {{{1.5 + swing, 0.12}, 0.8}, {{1.5 - swing, -0.12}, 0.8}};
}

TEST(TrackerInitiation, FollowedPersonStartsByPathLengthNotByDisplacement) {
  Tracker path(PairsOnly());
  TrackerConfig disp_cfg = PairsOnly();
  disp_cfg.motion = InitiationMotion::kDisplacement;
  Tracker disp(disp_cfg);
  double started_at = -1.0;
  for (int k = 0; k * kDt <= 6.0; ++k) {
    const double t = k * kDt;
    path.Update(Scan(t, FollowedLegs(t)));
    disp.Update(Scan(t, FollowedLegs(t)));
    if (started_at < 0 && !path.People().empty()) started_at = t;
  }
  // Each leg travels 0.6 m per cycle less what the 0.1 m dead band keeps back: δ within 1.5 s.
  ASSERT_GT(started_at, 0.0);
  EXPECT_LT(started_at, 1.5);
  ASSERT_EQ(path.People().size(), 1u);
  EXPECT_NEAR(path.People()[0].position.x(), 1.5, 0.2);
  EXPECT_TRUE(disp.People().empty());  // never 0.5 m from where the legs paired
}

TEST(TrackerInitiation, JitterBelowTheDeadBandNeverStartsAPerson) {
  Tracker tr;
  for (int k = 0; k * kDt <= 10.0; ++k) {
    // Two chair legs 0.3 m apart whose cluster centres jitter by up to ±3 cm.
    const double j = 0.03 * std::sin(1.7 * k) * std::cos(0.3 * k);
    tr.Update(Scan(k * kDt, {{{2.0 + j, 0.15 - j}, 0.9}, {{2.0 - j, -0.15 + j}, 0.9}}));
  }
  EXPECT_TRUE(tr.People().empty());
  for (const LegTrack& l : tr.Legs()) EXPECT_EQ(l.path_m, 0.0);
}

TEST(TrackerInitiation, WeakDetectionsContinueATrackButNeverStartOne) {
  Tracker tr;
  tr.Update(Scan(0.0, {{{1.0, 0.0}, 0.8}}));
  ASSERT_EQ(tr.Legs().size(), 1u);
  const std::uint32_t id = tr.Legs()[0].id;
  // The classifier then says 0.15 (< γ) for a leg moving at 1 m/s: the same track follows it, and
  // its points stay out of the free-space grid.
  for (int k = 1; k <= 40; ++k) {
    const Eigen::Vector2d at(1.0 + k * kDt, 0.0);
    tr.Update(Scan(k * kDt, {}, {{{at, 0.15}, {at}}}));
    ASSERT_EQ(tr.Legs().size(), 1u) << k;
    EXPECT_EQ(tr.Legs()[0].id, id);
  }
  EXPECT_NEAR(tr.Legs()[0].filter.position().x(), 2.0, 0.05);
  EXPECT_GT(tr.Legs()[0].confidence, 0.1);  // Eq. 6 converges to 0.15, above c_min
  EXPECT_TRUE(tr.IsFree({2.0, 0.0}));
  // A weak detection far from every track starts nothing; its points count as static.
  Tracker fresh;
  for (int k = 0; k < 40; ++k) fresh.Update(Scan(k * kDt, {}, {{{{3.0, 1.0}, 0.2}, {{3.0, 1.0}}}}));
  EXPECT_TRUE(fresh.Legs().empty());
  EXPECT_FALSE(fresh.IsFree({3.0, 1.0}));
}

TEST(TrackerInitiation, WithoutWeakContinuationTheTrackIsLost) {
  TrackerConfig c;
  c.weak_detections_continue = false;
  Tracker tr(c);
  tr.Update(Scan(0.0, {{{1.0, 0.0}, 0.8}}));
  for (int k = 1; k <= 40; ++k) {
    const Eigen::Vector2d at(1.0 + k * kDt, 0.0);
    tr.Update(Scan(k * kDt, {}, {{{at, 0.15}, {at}}}));
  }
  EXPECT_TRUE(tr.Legs().empty());  // P00 passed ε without updates
}

// One leg walking at 1 m/s along +x with the given classifier confidence: number of people.
std::size_t RunOneLeg(const TrackerConfig& c, double conf, double seconds) {
  Tracker tr(c);
  for (int k = 0; k * kDt <= seconds; ++k) tr.Update(Scan(k * kDt, {{{k * kDt, 0.0}, conf}}));
  return tr.People().size();
}

TEST(TrackerInitiation, OneConfidentWalkingLegStartsAOneLeggedPerson) {
  const TrackerConfig c;
  EXPECT_EQ(RunOneLeg(c, 0.8, 0.3), 0u);  // 0.3 m < δ
  EXPECT_EQ(RunOneLeg(c, 0.8, 1.5), 1u);
  EXPECT_EQ(RunOneLeg(c, 0.2, 1.5), 0u);  // track confidence 0.2 < single_leg_min_confidence
  EXPECT_EQ(RunOneLeg(PairsOnly(), 0.8, 1.5), 0u);
}

TEST(TrackerInitiation, GateGrowsWithTheScanPeriod) {
  // At 7.5 Hz a leg 0.5 m off its prediction is still the same leg (0.35 + 1.5 · 0.133 = 0.55 m);
  // with the paper's fixed 0.4 m it becomes a new track.
  TrackerConfig scaled;
  scaled.kalman.reference_period_s = 0.025;
  TrackerConfig fixed = scaled;
  fixed.gate_m = 0.4;
  fixed.gate_speed_mps = 0.0;
  for (const auto& [cfg, expect_same] : {std::pair{scaled, true}, std::pair{fixed, false}}) {
    Tracker tr(cfg);
    tr.Update(Scan(0.0, {{{1.0, 0.0}, 0.8}}));
    tr.Update(Scan(1.0 / 7.5, {{{1.5, 0.0}, 0.8}}));
    ASSERT_FALSE(tr.Legs().empty());
    EXPECT_EQ(tr.Legs().size() == 1u && tr.Legs()[0].id == 1u, expect_same);
  }
}

TEST(TrackerInitiation, PairPathCountsFromWhenThePairFormed) {
  // Two legs each walk 1 m alone, meet and then stand side by side: they travelled δ in their
  // lives, but not together, so no pair start.
  Tracker tr(PairsOnly());
  for (int k = 0; k * kDt <= 3.0; ++k) {
    const double t = k * kDt, u = std::min(t, 1.0);
    tr.Update(Scan(t, {{{u, 0.0}, 0.8}, {{1.0, 1.25 - u}, 0.8}}));
  }
  ASSERT_EQ(tr.Legs().size(), 2u);
  for (const LegTrack& l : tr.Legs()) EXPECT_GE(l.path_m, 0.9);
  EXPECT_TRUE(tr.People().empty());
}

TEST(TrackerInitiation, TwoCloseWalkingLegsStartOnePairNotOneLeggedPeople) {
  Tracker tr;
  for (int k = 0; k * kDt <= 2.0; ++k) {
    const double t = k * kDt, swing = 0.15 * std::sin(2.0 * M_PI * t);
    tr.Update(Scan(t, {{{t + swing, 0.12}, 0.8}, {{t - swing, -0.12}, 0.8}}));
  }
  EXPECT_EQ(tr.People().size(), 1u);
  EXPECT_EQ(tr.Stats().people_started, 1u);
  EXPECT_EQ(tr.Stats().people_started_single, 0u);  // each leg had the other near: the pair rule's
}

TEST(TrackerInitiation, ALoneLegOnStaticGroundDoesNotStart) {
  // The same walking leg, over cells that hold non-leg points the whole time (a wall's end
  // sliding along as the robot moves): not in free space, never a person.
  std::vector<Eigen::Vector2d> wall;
  for (int i = 0; i <= 40; ++i) wall.emplace_back(0.05 * i, 0.0);
  Tracker tr;
  for (int k = 0; k * kDt <= 1.5; ++k) tr.Update(Scan(k * kDt, {{{k * kDt, 0.0}, 0.8}}, {}, wall));
  EXPECT_TRUE(tr.People().empty());
}

TEST(TrackerInitiation, ALegLeavingAPersonDoesNotStartAnotherAtOnce) {
  // A walking pair becomes a person; from 3 s one leg drifts sideways at 1 m/s and leaves it
  // when the legs are 0.8 m apart (t ≈ 3.56 s). It has walked metres in its life, but a
  // one-legged start counts only its path since it left.
  Tracker tr;
  double left_at = -1.0;
  for (int k = 0; k * kDt <= 3.7; ++k) {
    const double t = k * kDt, side = 0.12 + std::max(0.0, t - 3.0);
    tr.Update(Scan(t, {{{t, 0.12}, 0.8}, {{t, -side}, 0.8}}));
    if (t < 3.0) continue;
    if (left_at < 0.0 && 0.12 + side > 0.8) left_at = t;
    ASSERT_EQ(tr.People().size(), 1u) << t;
  }
  EXPECT_GT(left_at, 0.0);
  EXPECT_EQ(tr.Stats().people_started_single, 0u);
}

TEST(TrackerInitiation, AStaticTrackDoesNotLiveOnWeakVotes) {
  // One strong vote on a table leg, then only weak ones (0.15 < γ): after weak_only_static_s the
  // weak votes no longer feed the unmoving track, it is deleted, and the table leg's points fill
  // the free-space grid.
  Tracker tr;
  const Eigen::Vector2d at(2.0, 0.0);
  tr.Update(Scan(0.0, {{at, 0.8}}));
  for (int k = 1; k * kDt <= 3.0; ++k) {
    tr.Update(Scan(k * kDt, {}, {{{at, 0.15}, {at}}}));
    if (k * kDt <= 1.0) {
      ASSERT_EQ(tr.Legs().size(), 1u) << k;
    }
  }
  EXPECT_TRUE(tr.Legs().empty());
  EXPECT_FALSE(tr.IsFree(at));
}

TEST(TrackerInitiation, PaperConfigurationFileSwitchesTheRulesOff) {
  const config::Document d = config::LoadFile(MWF_SOURCE_DIR "/worlds/params/tracker_paper.yaml");
  config::MapReader root(d.root, d.file);
  config::MapReader t = root.Child("tracker");
  const TrackerConfig c = LoadTrackerConfig(t);
  root.Finish();
  EXPECT_EQ(c.motion, InitiationMotion::kDisplacement);
  EXPECT_FALSE(c.weak_detections_continue);
  EXPECT_EQ(c.single_leg_min_confidence, 0.0);
  EXPECT_EQ(c.gate_m + c.gate_speed_mps * 1.0, 0.4);  // a fixed gate at every rate
  EXPECT_EQ(RunOneLeg(c, 0.8, 1.5), 0u);
}

}  // namespace
}  // namespace mwf::tracking
