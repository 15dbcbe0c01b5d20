#include "core/tracking/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace mwf::tracking {
namespace {

constexpr double kDt = 0.025;

TrackerInput Scan(double t, std::vector<LegDetection> legs, std::vector<Eigen::Vector2d> statics = {}) {
  TrackerInput in;
  in.stamp_s = t;
  in.legs = std::move(legs);
  in.static_points = std::move(statics);
  return in;
}

// Two legs of a walker at centre c moving with velocity v: ±0.12 m sideways, ±0.15 m gait swing.
std::vector<LegDetection> Walker(const Eigen::Vector2d& c, const Eigen::Vector2d& v, double t, double conf = 0.8) {
  const Eigen::Vector2d dir = v.norm() > 0 ? Eigen::Vector2d(v.normalized()) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d side(-dir.y(), dir.x());
  const double swing = 0.15 * std::sin(2.0 * M_PI * 1.0 * t) * (v.norm() > 0 ? 1.0 : 0.0);
  return {{c + 0.12 * side + swing * dir, conf}, {c - 0.12 * side - swing * dir, conf}};
}

TEST(Tracker, UnmatchedDetectionStartsTrackAtRestWithDetectionConfidence) {
  Tracker tr;
  ASSERT_TRUE(tr.Update(Scan(0.0, {{{1.0, 2.0}, 0.7}})));
  ASSERT_EQ(tr.Legs().size(), 1u);
  EXPECT_EQ(tr.Legs()[0].filter.state(), Eigen::Vector4d(1, 2, 0, 0));
  EXPECT_EQ(tr.Legs()[0].confidence, 0.7);
  EXPECT_TRUE(tr.People().empty());
}

TEST(Tracker, ConfidenceFollowsEquation6) {
  Tracker tr;
  tr.Update(Scan(0.0, {{{1.0, 0.0}, 0.5}}));
  tr.Update(Scan(kDt, {{{1.0, 0.0}, 0.9}}));
  EXPECT_NEAR(tr.Legs()[0].confidence, 0.95 * 0.5 + 0.05 * 0.9, 1e-12);
  tr.Update(Scan(2 * kDt, {}));  // unmatched: d_c = 0
  EXPECT_NEAR(tr.Legs()[0].confidence, 0.95 * (0.95 * 0.5 + 0.05 * 0.9), 1e-12);
}

TEST(Tracker, UnmatchedTrackIsDeletedWhenP00ExceedsEpsilon) {
  Tracker tr;
  tr.Update(Scan(0.0, {{{1.0, 0.0}, 0.9}}));
  // P00 after k predictions only: 0.897 at k = 16, 0.956 at k = 17 (hand-computed).
  for (int k = 1; k <= 16; ++k) {
    tr.Update(Scan(k * kDt, {}));
    ASSERT_EQ(tr.Legs().size(), 1u) << k;
  }
  EXPECT_NEAR(tr.Legs()[0].filter.covariance()(0, 0), 0.89675, 1e-9);
  tr.Update(Scan(17 * kDt, {}));
  EXPECT_TRUE(tr.Legs().empty());
}

TEST(Tracker, TrackIsDeletedWhenConfidenceFallsBelowCmin) {
  Tracker tr;
  tr.Update(Scan(0.0, {{{1.0, 0.0}, 0.5}}));
  // Matched with zero-confidence detections: c = 0.5·0.95^k < 0.1 first at k = 32.
  for (int k = 1; k <= 31; ++k) {
    tr.Update(Scan(k * kDt, {{{1.0, 0.0}, 0.0}}));
    ASSERT_EQ(tr.Legs().size(), 1u) << k;
  }
  tr.Update(Scan(32 * kDt, {{{1.0, 0.0}, 0.0}}));
  EXPECT_TRUE(tr.Legs().empty());
}

// Runs a walker for `seconds` from x = 0 along +x at 1 m/s and returns the number of people.
std::size_t RunWalker(const TrackerConfig& cfg, double seconds, double conf, double leg_gap_scale = 1.0,
                      const std::vector<Eigen::Vector2d>& statics = {}, double speed = 1.0) {
  Tracker tr(cfg);
  const double dt = cfg.kalman.reference_period_s;
  for (int k = 0; k * dt <= seconds; ++k) {
    const double t = k * dt;
    auto legs = Walker({speed * t, 0.0}, {speed, 0.0}, t, conf);
    const Eigen::Vector2d mid = 0.5 * (legs[0].position + legs[1].position);
    for (auto& l : legs) l.position = mid + leg_gap_scale * (l.position - mid);
    tr.Update(Scan(t, legs, statics));
  }
  return tr.People().size();
}

TEST(Tracker, PersonStartsOnlyAfterBothLegsMovedDelta) {
  const TrackerConfig cfg;
  EXPECT_EQ(RunWalker(cfg, 0.3, 0.8), 0u);  // moved 0.3 m < δ
  EXPECT_EQ(RunWalker(cfg, 1.5, 0.8), 1u);
  EXPECT_EQ(RunWalker(cfg, 3.0, 0.8, 1.0, {}, 0.0), 0u);  // standing still: never
}

// A person standing at `at` for `seconds`, with the expected-person region `region` set.
TrackerStats RunStander(const Eigen::Vector2d& at, double seconds, const std::optional<ExpectedPersonRegion>& region,
                        std::size_t* people, const std::vector<Eigen::Vector2d>& statics = {}) {
  Tracker tr;
  tr.SetExpectedPerson(region);
  for (int k = 0; k * kDt <= seconds; ++k) tr.Update(Scan(k * kDt, Walker(at, {0.0, 0.0}, k * kDt), statics));
  *people = tr.People().size();
  return tr.Stats();
}

TEST(Tracker, StandingPersonStartsOnlyInsideTheExpectedRegion) {
  const ExpectedPersonRegion region{{0.0, 0.0}, {4.0, 0.0}, 0.5};  // capsule along +x
  EXPECT_TRUE(region.Contains({2.0, 0.49}));
  EXPECT_TRUE(region.Contains({-0.4, 0.2}));   // round end
  EXPECT_FALSE(region.Contains({4.4, 0.4}));   // outside the round end (0.57 m from (4, 0))
  EXPECT_FALSE(region.Contains({2.0, 0.6}));
  ExpectedPersonRegion wedge = region;
  wedge.half_angle_rad = M_PI / 4;
  EXPECT_TRUE(wedge.Contains({2.0, 1.9}));    // 43.5° off the axis, 2.76 m out
  EXPECT_FALSE(wedge.Contains({2.0, 2.1}));   // 46.4° off
  EXPECT_FALSE(wedge.Contains({3.5, 3.5}));   // 45° but 4.95 m out, beyond length + radius
  std::size_t people = 0;
  TrackerStats st = RunStander({3.0, 0.2}, 1.0, region, &people);
  EXPECT_EQ(people, 1u);
  EXPECT_EQ(st.people_started_in_region, 1u);
  RunStander({3.0, 1.5}, 3.0, region, &people);  // a stander outside the region: never
  EXPECT_EQ(people, 0u);
  RunStander({3.0, 0.2}, 3.0, std::nullopt, &people);  // no region: the δ rule as before
  EXPECT_EQ(people, 0u);
  std::vector<Eigen::Vector2d> clutter;  // the free-space test still applies inside the region
  for (double x = 2.5; x <= 3.5; x += 0.05)
    for (double y = -0.3; y <= 0.7; y += 0.05) clutter.emplace_back(x, y);
  RunStander({3.0, 0.2}, 3.0, region, &people, clutter);
  EXPECT_EQ(people, 0u);
}

TEST(Tracker, PersonNeedsConfidenceAboveCmin) {
  // α = 0.5 and d_c = c_min = 0.25 make the confidence exactly c_min: kept, but not above it.
  TrackerConfig cfg;
  cfg.confidence_alpha = 0.5;
  cfg.c_min = 0.25;
  cfg.kalman.reference_period_s = 0.25;
  cfg.kalman.q = 0.5;  // same noise per second as the defaults
  cfg.gate_m = 0.6;
  EXPECT_EQ(RunWalker(cfg, 3.0, 0.25), 0u);
  EXPECT_EQ(RunWalker(cfg, 3.0, 0.26), 1u);
}

TEST(Tracker, PersonNeedsFreeSpace) {
  std::vector<Eigen::Vector2d> wall;  // static (non-leg) points covering the whole walk
  for (double x = -0.5; x <= 3.0; x += 0.05)
    for (double y = -0.4; y <= 0.4; y += 0.05) wall.emplace_back(x, y);
  EXPECT_EQ(RunWalker(TrackerConfig{}, 2.0, 0.8, 1.0, wall), 0u);
  std::vector<Eigen::Vector2d> aside;  // the same clutter 2 m away does not matter
  for (const auto& p : wall) aside.emplace_back(p.x(), p.y() + 2.0);
  EXPECT_EQ(RunWalker(TrackerConfig{}, 2.0, 0.8, 1.0, aside), 1u);
}

TEST(Tracker, PersonNeedsPlausibleLegDistance) {
  TrackerConfig pairs_only;
  pairs_only.single_leg_min_confidence = 0.0;
  EXPECT_EQ(RunWalker(pairs_only, 2.0, 0.8, 4.0), 0u);  // legs ~1 m apart are no pair
  EXPECT_EQ(RunWalker(pairs_only, 2.0, 0.8, 2.0), 1u);  // ~0.5 m apart
  // At the defaults each of two far-apart walking legs is a one-legged person of its own.
  EXPECT_EQ(RunWalker(TrackerConfig{}, 2.0, 0.8, 4.0), 2u);
  EXPECT_EQ(RunWalker(TrackerConfig{}, 2.0, 0.8, 2.0), 1u);
}

TEST(Tracker, PersonSurvivesOcclusionOfOneLegWithSameId) {
  Tracker tr;
  std::uint32_t id = 0;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * kDt;
    auto legs = Walker({t, 0.0}, {1.0, 0.0}, t);
    const bool occluded = k >= 80 && k < 140;  // 1.5 s without the second leg
    if (occluded) legs.pop_back();
    tr.Update(Scan(t, legs));
    const auto people = tr.People();
    if (k == 60) {
      ASSERT_EQ(people.size(), 1u);
      id = people[0].id;
    }
    if (k > 60) {
      ASSERT_EQ(people.size(), 1u) << k;
      EXPECT_EQ(people[0].id, id) << k;
      EXPECT_TRUE(people[0].position.allFinite());
      EXPECT_NEAR(people[0].position.y(), 0.0, 0.3) << k;
    }
    if (k == 130) {  // only one leg left: the person sits on it
      EXPECT_NEAR(people[0].position.y(), 0.12, 0.1);
    }
  }
}

TEST(Tracker, TwoPeopleCrossingKeepTheirIds) {
  // A walks +x along y = 0.35, B walks -x along y = -0.35; they pass each other at t = 2 s.
  Tracker tr;
  std::map<char, std::uint32_t> ids;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * kDt;
    const Eigen::Vector2d a(-2.4 + 1.2 * t, 0.35), b(2.4 - 1.2 * t, -0.35);
    auto legs = Walker(a, {1.2, 0.0}, t);
    auto legs_b = Walker(b, {-1.2, 0.0}, t + 0.3);
    legs.insert(legs.end(), legs_b.begin(), legs_b.end());
    tr.Update(Scan(t, legs));
    const auto people = tr.People();
    if (k < 60) continue;
    ASSERT_EQ(people.size(), 2u) << k;
    for (const PersonTrack& p : people) {
      const char who = (p.position - a).norm() < (p.position - b).norm() ? 'A' : 'B';
      EXPECT_LT((p.position - (who == 'A' ? a : b)).norm(), 0.3) << k;
      if (!ids.count(who)) ids[who] = p.id;
      EXPECT_EQ(ids[who], p.id) << "id swap at k=" << k;
    }
  }
  EXPECT_EQ(ids.size(), 2u);
}

TEST(Tracker, SameBehaviourAt10Hz) {
  // leg_tracker's data rate: q scales with the period, so a walker starts a person and a lost leg is
  // deleted after a similar time (0.4 s at 40 Hz, here 0.3 s = 3 scans) as at 40 Hz.
  Tracker tr;
  const double dt = 0.1;
  int k = 0;
  for (; k * dt <= 2.0; ++k) tr.Update(Scan(k * dt, Walker({k * dt, 0.0}, {1.0, 0.0}, k * dt)));
  ASSERT_EQ(tr.People().size(), 1u);
  ASSERT_EQ(tr.Legs().size(), 2u);
  int lost_after = 0;
  for (int j = 1; j <= 10 && !tr.Legs().empty(); ++j, ++k) {
    tr.Update(Scan(k * dt, {}));
    lost_after = j;
  }
  EXPECT_EQ(lost_after, 3);
}

TEST(Tracker, TracksLiveInOdometryFrame) {
  // A static leg seen from a robot driving +x: in the scan frame it moves, in odom it stays.
  Tracker tr;
  for (int k = 0; k < 40; ++k) {
    TrackerInput in = Scan(k * kDt, {{{3.0 - 0.02 * k, 0.0}, 0.8}});
    in.scan_in_odom = Pose2{0.02 * k, 0.0, 0.0};
    tr.Update(in);
  }
  ASSERT_EQ(tr.Legs().size(), 1u);
  EXPECT_NEAR(tr.Legs()[0].filter.position().x(), 3.0, 1e-9);
  EXPECT_NEAR(tr.Legs()[0].filter.velocity().norm(), 0.0, 1e-9);
}

TEST(Tracker, TimeGoingBackwardsIsSkippedWithoutTouchingState) {
  Tracker tr;
  for (int k = 0; k < 20; ++k) tr.Update(Scan(k * kDt, Walker({k * kDt, 0.0}, {1.0, 0.0}, k * kDt)));
  const Eigen::Vector4d before = tr.Legs()[0].filter.state();
  EXPECT_FALSE(tr.Update(Scan(0.1, {{{5.0, 5.0}, 0.9}})));
  EXPECT_FALSE(tr.Update(Scan(19 * kDt, {{{5.0, 5.0}, 0.9}})));  // same stamp
  EXPECT_FALSE(tr.Update(Scan(std::numeric_limits<double>::quiet_NaN(), {})));
  TrackerInput bad_pose = Scan(1.0, {});
  bad_pose.scan_in_odom.theta = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(tr.Update(bad_pose));
  EXPECT_EQ(tr.Stats().scans_skipped_time, 3u);
  EXPECT_EQ(tr.Stats().scans_skipped_pose, 1u);
  EXPECT_EQ(tr.Legs().size(), 2u);
  EXPECT_EQ(tr.Legs()[0].filter.state(), before);
  EXPECT_TRUE(tr.Update(Scan(20 * kDt, Walker({0.5, 0.0}, {1.0, 0.0}, 0.5))));
}

TEST(Tracker, LargeGapResetsTracksAndKeepsIdsMonotonic) {
  Tracker tr;
  double t = 0;
  for (; t < 2.0; t += kDt) tr.Update(Scan(t, Walker({t, 0.0}, {1.0, 0.0}, t)));
  ASSERT_EQ(tr.People().size(), 1u);
  const std::uint32_t first = tr.People()[0].id;
  const double t0 = t + 5.0;  // 5 s without scans
  for (t = t0; t < t0 + 2.0; t += kDt) tr.Update(Scan(t, Walker({t - t0, 0.0}, {1.0, 0.0}, t)));
  EXPECT_EQ(tr.Stats().resets, 1u);
  ASSERT_EQ(tr.People().size(), 1u);
  EXPECT_GT(tr.People()[0].id, first);
  EXPECT_TRUE(tr.People()[0].position.allFinite());
}

TEST(Tracker, NonFiniteDetectionsAndEmptyScansNeverMakeNanTracks) {
  Tracker tr;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) {
    std::vector<LegDetection> d = {{{nan, 1.0}, 0.9}, {{1.0, inf}, 0.9}, {{1.0, 1.0}, nan}};
    if (k % 10 != 0) d.push_back({{1.0 + 0.01 * k, 1.0}, 0.9});
    tr.Update(Scan(k * kDt, d, {{nan, nan}, {inf, 0.0}}));
    for (const auto& l : tr.Legs()) ASSERT_TRUE(l.filter.state().allFinite() && l.filter.covariance().allFinite());
  }
  EXPECT_EQ(tr.Stats().detections_dropped, 300u);
  EXPECT_EQ(tr.Legs().size(), 1u);
  for (int k = 100; k < 200; ++k) tr.Update(Scan(k * kDt, {}));
  EXPECT_TRUE(tr.Legs().empty());
}

TEST(Tracker, PeopleInScanFrame) {
  PersonTrack p;
  p.id = 3;
  p.position = {2.0, 1.0};
  p.velocity = {1.0, 0.0};
  p.covariance << 0.04, 0.0, 0.0, 0.01;
  const auto out = PeopleInFrame({p}, Pose2{1.0, 1.0, M_PI / 2});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].position.x(), 0.0, 1e-12);
  EXPECT_NEAR(out[0].position.y(), -1.0, 1e-12);
  EXPECT_NEAR(out[0].velocity.y(), -1.0, 1e-12);
  EXPECT_NEAR(out[0].covariance(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(out[0].covariance(1, 1), 0.04, 1e-12);
}

}  // namespace
}  // namespace mwf::tracking
