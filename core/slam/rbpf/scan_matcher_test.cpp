#include "core/slam/rbpf/scan_matcher.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/slam/rbpf/exp_neg.hpp"
#include "core/slam/rbpf/sim_room_testing.hpp"
#include "core/types/rng.hpp"

namespace mwf::slam::rbpf {
namespace {

grid::GridConfig Grid(double res) {
  grid::GridConfig g;
  g.resolution_m = res;
  return g;
}

using testing::BeamsOf;
using testing::InsertScan;

TEST(ScanMatcher, ScoresOneCellExactly) {
  grid::LogOddsGrid map(Grid(0.1));
  map.Add(5, 0, 1.0f);  // occupied cell centred at (0.55, 0.05)
  ScanMatcher m(MatcherConfig{});
  MatchBeams b;
  b.points = {{0.55, 0.05}};
  b.dirs = {{1.0, 0.0}};
  EXPECT_DOUBLE_EQ(m.Score(map, Pose2{}, b), 1.0);
  const ScanLikelihood at_centre = m.LikelihoodAndScore(map, Pose2{}, b);
  EXPECT_EQ(at_centre.matched, 1);
  EXPECT_DOUBLE_EQ(at_centre.log_likelihood, 0.0);
  // 3 cm short: the same cell is the nearest (within the 3×3 kernel), d² = 0.0009.
  const Pose2 shifted{-0.03, 0.0, 0.0};
  EXPECT_NEAR(m.Score(map, shifted, b), std::exp(-0.0009 / 0.05), 1e-12);
  EXPECT_NEAR(m.LikelihoodAndScore(map, shifted, b).log_likelihood, -0.0009 / 0.075, 1e-12);
  // Far away: no occupied cell in the kernel; the null likelihood applies.
  const ScanLikelihood far = m.LikelihoodAndScore(map, Pose2{2.0, 0.0, 0.0}, b);
  EXPECT_EQ(far.matched, 0);
  EXPECT_DOUBLE_EQ(far.score, 0.0);
  EXPECT_DOUBLE_EQ(far.log_likelihood, -0.5 / 0.075);
}

// The climb's bounded score and the fit's log-likelihood give the values of the full functions bit
// for bit: at 200 poses around the truth of a room (0-10 cm, 0-0.1 rad off), ScoreAbove against a
// threshold just below, at and above the true score.
TEST(ScanMatcher, BoundedScoreAndLogLikelihoodMatchTheFullSums) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase();
  const ScanMatcher m{MatcherConfig{}};
  Rng rng(3, "bounded");
  int stopped = 0;
  for (int k = 0; k < 200; ++k) {
    const Pose2 p{room.truth.x + 0.1 * rng.Uniform(-1, 1), room.truth.y + 0.1 * rng.Uniform(-1, 1),
                  room.truth.theta + 0.1 * rng.Uniform(-1, 1)};
    const double full = m.Score(room.map, p, room.beams);
    EXPECT_EQ(m.ScoreAbove(room.map, p, room.beams, full - 1e-9), full);
    EXPECT_LE(m.ScoreAbove(room.map, p, room.beams, full), full);
    const double best = m.Score(room.map, room.truth, room.beams);
    const double bounded = m.ScoreAbove(room.map, p, room.beams, best);
    if (full > best) EXPECT_EQ(bounded, full);
    else EXPECT_LT(bounded, best);
    stopped += bounded != full;
    EXPECT_EQ(m.LogLikelihood(room.map, p, room.beams), m.LikelihoodAndScore(room.map, p, room.beams).log_likelihood);
  }
  EXPECT_GT(stopped, 100);  // most poses this far off stop early against the truth's score
}

// Scoring the beams in another order (as the climb does, ScanMatcher::Optimize) gives Score's value
// bit for bit when the sum runs to the end, records every beam's term, and stops below the threshold
// only when the full score is below it, leaving the terms of the beams not reached as they were: at
// 200 poses around the truth of a room, each in a random order.
TEST(ScanMatcher, ScoreInAnyOrderMatchesTheFullSum) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase();
  const ScanMatcher m{MatcherConfig{}};
  Rng rng(5, "order");
  const std::size_t n = room.beams.points.size();
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::vector<double> terms(n), single(n);
  const double best = m.Score(room.map, room.truth, room.beams);
  int stopped = 0;
  for (int k = 0; k < 200; ++k) {
    for (std::size_t i = n - 1; i > 0; --i)  // Fisher-Yates with the test's own stream
      std::swap(order[i], order[static_cast<std::size_t>(rng.Uniform() * static_cast<double>(i + 1)) % (i + 1)]);
    const Pose2 p{room.truth.x + 0.1 * rng.Uniform(-1, 1), room.truth.y + 0.1 * rng.Uniform(-1, 1),
                  room.truth.theta + 0.1 * rng.Uniform(-1, 1)};
    const double full = m.Score(room.map, p, room.beams);
    EXPECT_EQ(m.ScoreInOrder(room.map, p, room.beams, -1e300, order.data(), terms.data()), full);
    for (std::size_t i = 0; i < n; ++i) {
      const MatchBeams one{{room.beams.points[i]}, {room.beams.dirs[i]}};
      single[i] = m.Score(room.map, p, one);
    }
    EXPECT_EQ(terms, single);
    // Thresholds next to the score itself, where the bound's margin decides.
    EXPECT_EQ(m.ScoreInOrder(room.map, p, room.beams, full - 1e-9, order.data(), terms.data()), full);
    EXPECT_LE(m.ScoreInOrder(room.map, p, room.beams, full, order.data(), terms.data()), full);
    std::fill(terms.begin(), terms.end(), -1.0);
    const double bounded = m.ScoreInOrder(room.map, p, room.beams, best, order.data(), terms.data());
    if (full > best) {
      EXPECT_EQ(bounded, full);
    } else {
      EXPECT_LT(bounded, best);
      // The beams reached hold their terms, the others still -1.
      for (std::size_t i = 0; i < n; ++i) {
        if (terms[i] != -1.0) {
          EXPECT_EQ(terms[i], single[i]);
        }
      }
    }
    stopped += bounded != full;
  }
  EXPECT_GT(stopped, 100);
  EXPECT_THROW(m.ScoreInOrder(room.map, room.truth, room.beams, 0.0, order.data(), nullptr), std::invalid_argument);
}

// GMapping's climb as it was written before ScoreInOrder: every move's score in full, in beam order.
// Optimize must reach the same pose, score and evaluation count bit for bit.
MatchResult ReferenceClimb(const ScanMatcher& m, const grid::LogOddsGrid& map, const Pose2& initial,
                           const MatchBeams& beams, const MatchBeams* coarse, const ClimbPenalty& penalty) {
  const MatcherConfig& c = m.config();
  auto penalty_at = [&penalty](const Pose2& p) { return penalty ? penalty(p) : 0.0; };
  MatchResult r;
  Pose2 current = initial;
  double current_score = 0.0, objective = 0.0, ldelta = c.lstep, adelta = c.astep;
  const MatchBeams* scored = nullptr;
  int loops = 0;
  for (int level = 0; level <= c.iterations && loops < 500; ++level, ldelta *= 0.5, adelta *= 0.5) {
    const MatchBeams& b = coarse != nullptr && level < c.coarse_levels ? *coarse : beams;
    if (scored != &b) {
      current_score = m.Score(map, current, b);
      objective = current_score - penalty_at(current);
      ++r.evaluations;
      scored = &b;
    }
    const std::array<Pose2, 6> moves = {Pose2{ldelta, 0, 0}, Pose2{-ldelta, 0, 0}, Pose2{0, ldelta, 0},
                                        Pose2{0, -ldelta, 0}, Pose2{0, 0, adelta}, Pose2{0, 0, -adelta}};
    int last_move = -1;
    while (loops++ < 500) {
      Pose2 best_local = current;
      int best_move = -1;
      for (int i = 0; i < 6; ++i) {
        if (last_move >= 0 && i == (last_move ^ 1)) continue;
        const Pose2& mv = moves[static_cast<std::size_t>(i)];
        const Pose2 candidate{current.x + mv.x, current.y + mv.y, WrapAngle(current.theta + mv.theta)};
        const double candidate_penalty = penalty_at(candidate);
        const double sc = m.Score(map, candidate, b);
        ++r.evaluations;
        if (sc > objective + candidate_penalty) {
          current_score = sc;
          objective = sc - candidate_penalty;
          best_local = candidate;
          best_move = i;
        }
      }
      if (best_move < 0) break;
      current = best_local;
      last_move = best_move;
    }
  }
  if (scored != &beams) current_score = m.Score(map, current, beams);
  r.laser_pose = current;
  r.score = current_score;
  return r;
}

TEST(ScanMatcher, ClimbMatchesTheFullScoreClimbBitForBit) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase();
  const MatchBeams coarse = ThinBeams(room.beams, 0.1);
  MatcherConfig with_coarse;
  with_coarse.coarse_levels = 3;
  const Pose2 truth = room.truth;
  const ClimbPenalty prior = [&truth](const Pose2& p) {
    return 40.0 * ((p.x - truth.x) * (p.x - truth.x) + (p.y - truth.y) * (p.y - truth.y)) + 5.0 * std::abs(p.theta - truth.theta);
  };
  Rng rng(9, "climb");
  int moved = 0;
  for (int k = 0; k < 60; ++k) {
    const Pose2 start{truth.x + 0.15 * rng.Uniform(-1, 1), truth.y + 0.15 * rng.Uniform(-1, 1),
                      truth.theta + 0.15 * rng.Uniform(-1, 1)};
    for (const MatcherConfig& c : {MatcherConfig{}, with_coarse}) {
      const ScanMatcher m(c);
      const MatchBeams* thin = c.coarse_levels > 0 ? &coarse : nullptr;
      for (const ClimbPenalty& penalty : {ClimbPenalty{}, prior}) {
        const MatchResult got = m.Optimize(room.map, start, room.beams, thin, penalty);
        const MatchResult want = ReferenceClimb(m, room.map, start, room.beams, thin, penalty);
        EXPECT_EQ(got.laser_pose.x, want.laser_pose.x);
        EXPECT_EQ(got.laser_pose.y, want.laser_pose.y);
        EXPECT_EQ(got.laser_pose.theta, want.laser_pose.theta);
        EXPECT_EQ(got.score, want.score);
        EXPECT_EQ(got.evaluations, want.evaluations);
        moved += want.laser_pose.x != start.x;
      }
    }
  }
  EXPECT_GT(moved, 200);  // the climbs do move
}

TEST(ScanMatcher, IgnoresTheBackSideOfAWall) {
  grid::LogOddsGrid map(Grid(0.1));
  map.Add(5, 0, 1.0f);
  map.Add(4, 0, 1.0f);  // a two-cell thick wall along the beam
  ScanMatcher m(MatcherConfig{});
  MatchBeams b;
  b.points = {{0.55, 0.05}};
  b.dirs = {{1.0, 0.0}};
  // The end point on cell 5 has occupied cell 4 behind it (towards the sensor), so cell 5 does not
  // count; cell 4 does (cell 3 behind it is free) at distance 0.1.
  EXPECT_NEAR(m.Score(map, Pose2{}, b), std::exp(-0.01 / 0.05), 1e-12);
}

class RoomMatch : public ::testing::TestWithParam<double> {};

TEST_P(RoomMatch, RecoversKnownOffset) {
  const double res = GetParam();
  const auto room = testing::AsymmetricRoom();
  grid::LogOddsGrid map(Grid(res));
  for (const Pose2& p : {Pose2{2.0, 2.0, 0.3}, Pose2{5.0, 2.5, 1.8}, Pose2{3.0, 6.0, -0.7}})
    InsertScan(map, testing::SimulateScan(room, p), p);
  const Pose2 truth{4.0, 3.8, 0.4};
  const MatchBeams beams = BeamsOf(testing::SimulateScan(room, truth));
  ScanMatcher m(MatcherConfig{});
  const Pose2 start{truth.x + 0.1, truth.y - 0.05, truth.theta + 0.05};
  const MatchResult r = m.Optimize(map, start, beams);
  EXPECT_NEAR(r.laser_pose.x, truth.x, res);  // GMapping score exp(-d²/sigma) is flat within a cell
  EXPECT_NEAR(r.laser_pose.y, truth.y, res);
  EXPECT_NEAR(r.laser_pose.theta, truth.theta, 0.01);
  EXPECT_GT(r.score, m.Score(map, start, beams));
  EXPECT_GT(r.evaluations, 6 * 5);
}

// Coarse-to-fine: the first 3 step sizes score end points 0.1 m apart, the rest every beam; the
// same offset is recovered, and the score returned is over every beam.
TEST_P(RoomMatch, CoarseLevelsRecoverTheOffset) {
  const double res = GetParam();
  const auto room = testing::AsymmetricRoom();
  grid::LogOddsGrid map(Grid(res));
  for (const Pose2& p : {Pose2{2.0, 2.0, 0.3}, Pose2{5.0, 2.5, 1.8}, Pose2{3.0, 6.0, -0.7}})
    InsertScan(map, testing::SimulateScan(room, p, 1081, 1.5 * M_PI, 30.0), p);
  const Pose2 truth{4.0, 3.8, 0.4};
  const MatchBeams beams = BeamsOf(testing::SimulateScan(room, truth, 1081, 1.5 * M_PI, 30.0));
  MatcherConfig mc;
  mc.coarse_levels = 3;
  const MatchBeams coarse = ThinBeams(beams, mc.coarse_point_spacing_m);
  ASSERT_LT(coarse.points.size(), beams.points.size() / 2);
  for (std::size_t i = 1; i < coarse.points.size(); ++i)
    EXPECT_GE((coarse.points[i] - coarse.points[i - 1]).norm(), mc.coarse_point_spacing_m);
  ScanMatcher m(mc);
  const Pose2 start{truth.x + 0.1, truth.y - 0.05, truth.theta + 0.05};
  const MatchResult r = m.Optimize(map, start, beams, &coarse);
  EXPECT_NEAR(r.laser_pose.x, truth.x, res);
  EXPECT_NEAR(r.laser_pose.y, truth.y, res);
  EXPECT_NEAR(r.laser_pose.theta, truth.theta, 0.01);
  EXPECT_DOUBLE_EQ(r.score, m.Score(map, r.laser_pose, beams));
  // Without the coarse set the same config climbs over every beam at every level.
  const MatchResult fine = ScanMatcher(MatcherConfig{}).Optimize(map, start, beams);
  EXPECT_EQ(m.Optimize(map, start, beams).laser_pose.x, fine.laser_pose.x);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, RoomMatch, ::testing::Values(0.05, 0.02));

// A climb penalty: an empty one and one that is 0 everywhere give GMapping's climb bit for bit; a
// motion-prior-like penalty around the start holds the pose where the score is flat (along a plain
// corridor whose ends a 30 m scanner does not see) and still lets the walls correct the rest.
TEST(ScanMatcher, PenaltyHoldsThePoseWhereTheScoreIsFlat) {
  const std::vector<testing::Segment> corridor = {{{-60.0, -1.1}, {60.0, -1.1}}, {{-60.0, 1.1}, {60.0, 1.1}}};
  grid::LogOddsGrid map(Grid(0.02));
  for (double x = -2.0; x <= 2.0; x += 0.5) {
    const Pose2 p{x, 0.0, 0.0};
    InsertScan(map, testing::SimulateScan(corridor, p, 1081, 1.5 * M_PI, 30.0), p);
  }
  const Pose2 truth{0.1, 0.0, 0.0};
  const MatchBeams beams = BeamsOf(testing::SimulateScan(corridor, truth, 1081, 1.5 * M_PI, 30.0));
  const Pose2 start{truth.x + 0.04, truth.y + 0.06, truth.theta + 0.02};
  const ScanMatcher m{MatcherConfig{}};
  const MatchResult plain = m.Optimize(map, start, beams);
  for (const ClimbPenalty& none : {ClimbPenalty{}, ClimbPenalty{[](const Pose2&) { return 0.0; }}}) {
    const MatchResult r = m.Optimize(map, start, beams, nullptr, none);
    EXPECT_EQ(r.laser_pose.x, plain.laser_pose.x);
    EXPECT_EQ(r.laser_pose.y, plain.laser_pose.y);
    EXPECT_EQ(r.laser_pose.theta, plain.laser_pose.theta);
    EXPECT_EQ(r.score, plain.score);
    EXPECT_EQ(r.evaluations, plain.evaluations);
  }
  // 20000 score units per m² from the start (2 units at 1 cm): above the score's noise along the
  // corridor (±5 of 975 over ±10 cm), far below what the walls give across it.
  const ClimbPenalty prior = [&start](const Pose2& p) {
    return 20000.0 * ((p.x - start.x) * (p.x - start.x) + (p.y - start.y) * (p.y - start.y));
  };
  const MatchResult held = m.Optimize(map, start, beams, nullptr, prior);
  EXPECT_NEAR(held.laser_pose.x, start.x, 0.015);  // along the corridor: nothing to correct
  EXPECT_NEAR(held.laser_pose.y, truth.y, 0.02);  // across it and in heading: the walls
  EXPECT_NEAR(held.laser_pose.theta, truth.theta, 0.005);
  EXPECT_EQ(held.score, m.Score(map, held.laser_pose, beams));  // the score alone, without the penalty
  // Without it the climb wanders along the corridor by the score's noise (here 6 cm).
  EXPECT_GT(std::abs(plain.laser_pose.x - start.x), 0.03);
}

// The kernel search, written cell by cell from the grid's public accessors: the nearest occupied
// cell's hit mean whose cell one step back along the beam is not occupied; < 0 when none.
double ReferenceNearestSquared(const grid::LogOddsGrid& map, const MatcherConfig& mc, const Eigen::Vector2d& hit,
                               const Eigen::Vector2d& dir) {
  const double res = map.resolution();
  const int cx = static_cast<int>(std::floor(hit.x() / res)), cy = static_cast<int>(std::floor(hit.y() / res));
  const int fx = static_cast<int>(std::floor(hit.x() / res - dir.x()));
  const int fy = static_cast<int>(std::floor(hit.y() / res - dir.y()));
  const float occ = map.config().occupied_logodds;
  double best = -1.0;
  for (int dy = -mc.kernel_size; dy <= mc.kernel_size; ++dy)
    for (int dx = -mc.kernel_size; dx <= mc.kernel_size; ++dx) {
      if (map.LogOdds(cx + dx, cy + dy) <= occ) continue;
      if (mc.free_check && map.LogOdds(fx + dx, fy + dy) > occ) continue;
      const double d2 = (map.HitMean(cx + dx, cy + dy) - hit).squaredNorm();
      if (best < 0 || d2 < best) best = d2;
    }
  return best;
}

// The cell-by-cell search with the matcher's own arithmetic (cells from hit · (1 / res), the offset
// of a cell's hit mean added to the distance to its centre), for a bit-for-bit comparison: every
// kernel path (GMapping's compiled one and the one sized by the config) must give this value.
double ExactNearestSquared(const grid::LogOddsGrid& map, const MatcherConfig& mc, const Eigen::Vector2d& hit,
                           const Eigen::Vector2d& dir) {
  const double res = map.resolution(), inv_res = 1.0 / res, to_m = res * (1.0 / grid::Tile::kMeanScale);
  const int cx = static_cast<int>(std::floor(hit.x() * inv_res)), cy = static_cast<int>(std::floor(hit.y() * inv_res));
  const int fx = static_cast<int>(std::floor(hit.x() * inv_res - dir.x()));
  const int fy = static_cast<int>(std::floor(hit.y() * inv_res - dir.y()));
  const float occ = map.config().occupied_logodds;
  double best = -1.0;
  for (int dy = -mc.kernel_size; dy <= mc.kernel_size; ++dy)
    for (int dx = -mc.kernel_size; dx <= mc.kernel_size; ++dx) {
      const int ix = cx + dx, iy = cy + dy;
      if (map.LogOdds(ix, iy) <= occ) continue;
      if (mc.free_check && map.LogOdds(fx + dx, fy + dy) > occ) continue;
      const grid::Tile::HitMean& m = map.TileOf(ix, iy)->hits[static_cast<std::size_t>(grid::TileIndex(ix, iy))];
      const double ex = ((ix + 0.5) * res - hit.x()) + to_m * m.dx, ey = ((iy + 0.5) * res - hit.y()) + to_m * m.dy;
      const double d2 = ex * ex + ey * ey;
      if (best < 0 || d2 < best) best = d2;
    }
  return best;
}

// The bit-mask kernel (one tile, packed kernel, or row by row across tile borders) gives the same
// distance as the cell-by-cell search, for kernel sizes 0-4 with and without the free check: close
// to the plain geometric one and equal bit for bit to the one with the matcher's arithmetic. (The
// search only: the beams are placed at the identity pose; PlacementEqualsTheScalarMapping covers the
// placing.)
TEST(ScanMatcher, KernelSearchEqualsCellByCellSearch) {
  grid::LogOddsGrid map(Grid(0.05));
  Rng rng(7, "kernel");
  for (int i = 0; i < 300; ++i) {  // rays round the corner of four tiles (cell 0 is a tile border)
    const Eigen::Vector2d o(rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0));
    const Eigen::Vector2d e(rng.Uniform(-4.0, 4.0), rng.Uniform(-4.0, 4.0));
    map.InsertBeam(o, e, true);
  }
  int matched = 0, total = 0;
  for (int k = 0; k <= 4; ++k)
    for (bool free_check : {true, false}) {
      MatcherConfig mc;
      mc.kernel_size = k;
      mc.free_check = free_check;
      const ScanMatcher m(mc);
      for (int i = 0; i < 4000; ++i) {
        const Eigen::Vector2d hit(rng.Uniform(-4.0, 4.0), rng.Uniform(-4.0, 4.0));
        const double a = rng.Uniform(-M_PI, M_PI);
        MatchBeams b;
        b.points = {hit};
        b.dirs = {{std::cos(a), std::sin(a)}};
        const double ref = ReferenceNearestSquared(map, mc, hit, b.dirs[0]);
        const ScanLikelihood l = m.LikelihoodAndScore(map, Pose2{}, b);
        ++total;
        if (ref < 0) {
          ASSERT_EQ(l.matched, 0) << "k " << k << " hit " << hit.transpose();
          continue;
        }
        ++matched;
        ASSERT_EQ(l.matched, 1) << "k " << k << " hit " << hit.transpose();
        ASSERT_NEAR(l.log_likelihood, -ref / mc.lsigma, 1e-12) << "k " << k << " hit " << hit.transpose();
        ASSERT_NEAR(m.Score(map, Pose2{}, b), std::exp(-ref / mc.sigma), 1e-12);
        const double exact = ExactNearestSquared(map, mc, hit, b.dirs[0]);
        ASSERT_EQ(l.log_likelihood, -exact / mc.lsigma) << "k " << k << " hit " << hit.transpose();
        ASSERT_EQ(m.Score(map, Pose2{}, b), ExpNeg(exact * (1.0 / mc.sigma))) << "k " << k << " hit " << hit.transpose();
      }
    }
  EXPECT_GT(matched, total / 10);  // the map is dense enough that the comparison means something
}

// Score and LogLikelihood, whose blocks place the beams as vector lanes, equal bit for bit the sums
// over beams placed one at a time by Pose2::PointMap and searched cell by cell, at 100 poses round the
// room's truth (0.2 m, and 0.1 rad or any heading) with GMapping's kernel and with one of size 2.
TEST(ScanMatcher, PlacementEqualsTheScalarMapping) {
  const testing::RoomMatchCase room = testing::MakeRoomMatchCase();
  Rng rng(13, "placement");
  MatcherConfig wide;
  wide.kernel_size = 2;
  int matched = 0;
  for (const MatcherConfig& mc : {MatcherConfig{}, wide}) {
    const ScanMatcher m(mc);
    for (int k = 0; k < 100; ++k) {
      const Pose2 p{room.truth.x + 0.2 * rng.Uniform(-1, 1), room.truth.y + 0.2 * rng.Uniform(-1, 1),
                    WrapAngle(room.truth.theta + (k < 80 ? 0.1 : 3.0) * rng.Uniform(-1, 1))};
      const Pose2::PointMap to_map = p.Mapping();
      double score = 0.0, log_likelihood = 0.0;
      for (std::size_t i = 0; i < room.beams.points.size(); ++i) {
        const Eigen::Vector2d& d = room.beams.dirs[i];
        const Eigen::Vector2d dir(to_map.c * d.x() - to_map.s * d.y(), to_map.s * d.x() + to_map.c * d.y());
        const double d2 = ExactNearestSquared(room.map, mc, to_map(room.beams.points[i]), dir);
        score += d2 >= 0 ? ExpNeg(d2 * (1.0 / mc.sigma)) : 0.0;
        log_likelihood += d2 >= 0 ? -d2 / mc.lsigma : mc.null_likelihood / mc.lsigma;
        matched += d2 >= 0;
      }
      ASSERT_EQ(m.Score(room.map, p, room.beams), score) << "pose " << p.x << " " << p.y << " " << p.theta;
      ASSERT_EQ(m.LogLikelihood(room.map, p, room.beams), log_likelihood);
    }
  }
  EXPECT_GT(matched, 20000);  // many beams match, so the comparison means something
}

TEST(ExpNeg, MatchesLibmToTheLastBits) {
  for (int i = 0; i < 200000; ++i) {
    const double x = 708.0 * i / 200000.0;
    const double want = std::exp(-x);
    ASSERT_LE(std::abs(ExpNeg(x) - want), 2e-15 * want) << "x = " << x;
  }
  EXPECT_EQ(ExpNeg(0.0), 1.0);
  EXPECT_EQ(ExpNeg(708.0), 0.0);  // exp(-708) is 3e-308: below it only subnormals remain
  EXPECT_EQ(ExpNeg(1e6), 0.0);
  EXPECT_EQ(ExpNeg(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(ExpNeg(std::numeric_limits<double>::quiet_NaN())));
}

TEST(ScanMatcher, RejectsBadConfig) {
  MatcherConfig c;
  c.sigma = 0.0;
  EXPECT_THROW(ScanMatcher{c}, std::invalid_argument);
}

}  // namespace
}  // namespace mwf::slam::rbpf
