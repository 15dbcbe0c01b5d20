#include "core/slam/rbpf/scan_matcher.hpp"

#include <gtest/gtest.h>

#include "core/slam/rbpf/sim_room_testing.hpp"

namespace mwf::slam::rbpf {
namespace {

grid::GridConfig Grid(double res) {
  grid::GridConfig g;
  g.resolution_m = res;
  return g;
}

MatchBeams BeamsOf(const LaserScan& s) {
  MatchBeams b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.IsValid(i)) continue;
    const Eigen::Vector2d d(std::cos(s.Angle(i)), std::sin(s.Angle(i)));
    b.points.push_back(d * s.ranges[i]);
    b.dirs.push_back(d);
  }
  return b;
}

void InsertScan(grid::LogOddsGrid& map, const LaserScan& s, const Pose2& laser) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.IsValid(i)) map.InsertBeam(laser.Translation(), laser.Transform(s.Point(i)), true);
}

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

INSTANTIATE_TEST_SUITE_P(Resolutions, RoomMatch, ::testing::Values(0.05, 0.02));

TEST(ScanMatcher, RejectsBadConfig) {
  MatcherConfig c;
  c.sigma = 0.0;
  EXPECT_THROW(ScanMatcher{c}, std::invalid_argument);
}

}  // namespace
}  // namespace mwf::slam::rbpf
