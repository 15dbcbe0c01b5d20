#include "agents/route.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "agents/route_follower.hpp"

namespace mwf::agents {
namespace {

TEST(Path, StraightLine) {
  const Path p({{0, 0}, {3, 4}}, 0.5);
  EXPECT_DOUBLE_EQ(p.Length(), 5.0);
  EXPECT_NEAR(p.PointAt(2.5).x(), 1.5, 1e-12);
  EXPECT_NEAR(p.PointAt(2.5).y(), 2.0, 1e-12);
  EXPECT_NEAR(p.HeadingAt(1.0), std::atan2(4, 3), 1e-12);
  EXPECT_NEAR(p.PointAt(99).x(), 3.0, 1e-12);  // clamped
}

TEST(Path, RightAngleCornerIsRounded) {
  // 4 m east then 4 m north, radius 1: tangent cut 1 m each side, quarter circle pi/2 m.
  const Path p({{0, 0}, {4, 0}, {4, 4}}, 1.0);
  EXPECT_NEAR(p.Length(), 3.0 + M_PI / 2.0 + 3.0, 1e-12);
  ASSERT_EQ(p.Arcs().size(), 1u);
  EXPECT_NEAR(p.Arcs()[0].radius_m, 1.0, 1e-12);
  EXPECT_NEAR(p.CurvatureAt(3.0 + 0.1), 1.0, 1e-12);  // left turn
  EXPECT_NEAR(p.CurvatureAt(1.0), 0.0, 1e-12);
  // Arc midpoint: centre (3, 1), at 45 degrees below-right.
  const double mid = p.VertexArcLength(1);
  EXPECT_NEAR(mid, 3.0 + M_PI / 4.0, 1e-12);
  EXPECT_NEAR(p.PointAt(mid).x(), 3.0 + std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.PointAt(mid).y(), 1.0 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.HeadingAt(mid), M_PI / 4.0, 1e-12);
  EXPECT_NEAR(p.PointAt(p.Length()).y(), 4.0, 1e-12);
  // Continuous: no jump anywhere along the path.
  for (double s = 0.0; s < p.Length(); s += 0.01) EXPECT_LT((p.PointAt(s + 0.01) - p.PointAt(s)).norm(), 0.0101);
}

TEST(Path, ShortSegmentsShrinkTheRadius) {
  const Path p({{0, 0}, {1, 0}, {1, 1}}, 5.0);
  ASSERT_EQ(p.Arcs().size(), 1u);
  EXPECT_NEAR(p.Arcs()[0].radius_m, 0.5, 1e-12);
}

TEST(RouteFollower, AcceleratesCruisesAndStopsAtTheEnd) {
  FollowerLimits lim;
  lim.default_speed_mps = 1.0;
  lim.accel_mps2 = 0.5;
  RouteFollower f({0, 0}, 0.0, {{{10, 0}, 0.0, 0.0}}, lim);
  double prev_v = 0.0, max_v = 0.0;
  int steps = 0;
  while (!f.Finished() && steps < 10000) {
    f.Step(0.01, false);
    // Acceleration-limited; the final snap onto the stop point drops < 0.1 m/s.
    EXPECT_LE(std::abs(f.Speed() - prev_v), 0.1);
    prev_v = f.Speed();
    max_v = std::max(max_v, f.Speed());
    ++steps;
  }
  EXPECT_TRUE(f.Finished());
  EXPECT_NEAR(f.Position().x(), 10.0, 1e-9);
  EXPECT_NEAR(max_v, 1.0, 1e-9);
  // 2 s up, 8 m at 1 m/s, 2 s down: about 12 s.
  EXPECT_NEAR(steps * 0.01, 12.0, 0.3);
}

TEST(RouteFollower, PausesAtWaypointAndHolds) {
  FollowerLimits lim;
  RouteFollower f({0, 0}, 0.0, {{{2, 0}, 0.5, 3.0}, {{4, 0}, 0.0, 0.0}}, lim);
  double t = 0.0, paused = 0.0;
  while (!f.Finished() && t < 60.0) {
    f.Step(0.01, false);
    t += 0.01;
    if (f.Pausing()) {
      paused += 0.01;
      EXPECT_NEAR(f.Position().x(), 2.0, 1e-9);
      EXPECT_EQ(f.Speed(), 0.0);
    }
    if (f.Position().x() < 2.0) {
      EXPECT_LE(f.Speed(), 0.5 + 1e-9);
    }
  }
  EXPECT_NEAR(paused, 3.0, 0.02);
  EXPECT_NEAR(f.Position().x(), 4.0, 1e-9);
  // A hold decelerates to a stop and stays.
  RouteFollower g({0, 0}, 0.0, {{{20, 0}, 0.0, 0.0}}, lim);
  for (int i = 0; i < 500; ++i) g.Step(0.01, false);
  const double v0 = g.Speed();
  EXPECT_GT(v0, 0.9);
  for (int i = 0; i < 300; ++i) g.Step(0.01, true);
  EXPECT_EQ(g.Speed(), 0.0);
  const double x = g.Position().x();
  for (int i = 0; i < 100; ++i) g.Step(0.01, true);
  EXPECT_EQ(g.Position().x(), x);
}

TEST(RouteFollower, SlowsDownInTightTurns) {
  FollowerLimits lim;
  lim.default_speed_mps = 1.5;
  lim.turn_radius_m = 0.3;
  lim.lateral_accel_mps2 = 0.6;
  RouteFollower f({0, 0}, 0.0, {{{6, 0}, 0.0, 0.0}, {{6, 6}, 0.0, 0.0}}, lim);
  double v_in_arc = 10.0;
  for (int i = 0; i < 3000 && !f.Finished(); ++i) {
    f.Step(0.01, false);
    if (f.path().CurvatureAt(f.ArcLength()) != 0.0) v_in_arc = std::min(v_in_arc, f.Speed());
    if (f.path().CurvatureAt(f.ArcLength()) != 0.0) {
      EXPECT_LE(f.Speed(), std::sqrt(0.6 * 0.3) + 0.01);
    }
  }
  EXPECT_LT(v_in_arc, 0.5);
  EXPECT_TRUE(f.Finished());
}

TEST(RouteFollower, UTurnAndDegenerateRoutesStayFinite) {
  FollowerLimits lim;
  RouteFollower f({0, 0}, 0.0, {{{3, 0}, 0.0, 0.0}, {{0, 0}, 0.0, 0.0}}, lim);
  for (int i = 0; i < 4000 && !f.Finished(); ++i) {
    f.Step(0.01, false);
    ASSERT_TRUE(std::isfinite(f.Position().x()) && std::isfinite(f.Position().y()) && std::isfinite(f.Heading()));
  }
  EXPECT_TRUE(f.Finished());
  EXPECT_NEAR(f.Position().norm(), 0.0, 1e-9);
  RouteFollower none({1, 2}, 0.5, {}, lim);
  none.Step(0.1, false);
  EXPECT_TRUE(none.Finished());
  EXPECT_EQ(none.Position(), Eigen::Vector2d(1, 2));
  EXPECT_EQ(none.Heading(), 0.5);
  // A waypoint on the start with a pause: stand there first, then go.
  RouteFollower here({0, 0}, 0.0, {{{0, 0}, 0.0, 1.0}, {{1, 0}, 0.0, 0.0}}, lim);
  for (int i = 0; i < 90; ++i) here.Step(0.01, false);
  EXPECT_EQ(here.Position().x(), 0.0);
  for (int i = 0; i < 500; ++i) here.Step(0.01, false);
  EXPECT_NEAR(here.Position().x(), 1.0, 1e-9);
}

}  // namespace
}  // namespace mwf::agents
