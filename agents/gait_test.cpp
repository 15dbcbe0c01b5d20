#include "agents/gait.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace mwf::agents {
namespace {

// Closest distance between the two leg circles' surfaces.
double Gap(const Gait& g) {
  const auto& l = g.Legs();
  return (l[0].center - l[1].center).norm() - l[0].radius_m - l[1].radius_m;
}

struct WalkStats {
  double separable_fraction = 0.0;
  bool merged_sometimes = false;
  long steps = 0;
  double max_leg_speed = 0.0;
  double min_slower_leg_speed = 1e9;
};

// Walks straight at constant speed v for `seconds` after a 2 s run-in; separable = gap > alpha.
WalkStats Walk(double v, double seconds, double alpha = 0.13) {
  GaitParams p;
  Gait g(p, {0, 0}, 0.0);
  const double dt = 0.005;
  double x = 0.0;
  for (double t = 0; t < 2.0; t += dt) {
    x += v * dt;
    g.Step(dt, {x, 0}, 0.0, v);
  }
  const long steps0 = g.Steps();
  WalkStats s;
  int n = 0, sep = 0;
  for (double t = 0; t < seconds; t += dt) {
    x += v * dt;
    g.Step(dt, {x, 0}, 0.0, v);
    ++n;
    if (Gap(g) > alpha) ++sep;
    else s.merged_sometimes = true;
    const double a = g.Legs()[0].velocity.norm(), b = g.Legs()[1].velocity.norm();
    s.max_leg_speed = std::max(s.max_leg_speed, std::max(a, b));
    s.min_slower_leg_speed = std::min(s.min_slower_leg_speed, std::max(a, b));
    EXPECT_LT(std::min(a, b), 1e-9) << "one leg is always in stance";
  }
  s.separable_fraction = static_cast<double>(sep) / n;
  std::printf("v=%.1f m/s: legs separable at alpha=%.2f m in %.0f%% of states\n", v, alpha, 100.0 * s.separable_fraction);
  s.steps = g.Steps() - steps0;
  return s;
}

TEST(Gait, LegsSeparableAtAlphaMostOfTheTimeAndMergeSometimes) {
  for (double v : {0.8, 1.0, 1.3}) {
    const WalkStats s = Walk(v, 10.0);
    EXPECT_GE(s.separable_fraction, 0.5) << "v=" << v;
    EXPECT_LT(s.separable_fraction, 0.98) << "v=" << v;
    EXPECT_TRUE(s.merged_sometimes) << "v=" << v;
  }
}

// Number of clusters a 0.25-degree laser at `eye` sees on the two legs, splitting consecutive hits
// farther apart than alpha (the segmentation of Leigh et al. 2015 / the paper's alpha).
int LaserClusters(const Gait& g, const Eigen::Vector2d& eye, double alpha) {
  const double step = 0.25 * M_PI / 180.0;
  const Eigen::Vector2d mid = (g.Legs()[0].center + g.Legs()[1].center) / 2.0 - eye;
  const double a0 = std::atan2(mid.y(), mid.x());
  int clusters = 0;
  bool have_prev = false;
  Eigen::Vector2d prev = Eigen::Vector2d::Zero();
  for (double a = a0 - 0.3; a <= a0 + 0.3; a += step) {
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = 1e9;
    for (const auto& leg : g.Legs()) {
      const Eigen::Vector2d oc = eye - leg.center;
      const double b = oc.dot(d), c = oc.squaredNorm() - leg.radius_m * leg.radius_m, disc = b * b - c;
      if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) best = std::min(best, -b - std::sqrt(disc));
    }
    if (best > 1e8) continue;
    const Eigen::Vector2d hit = eye + best * d;
    if (!have_prev || (hit - prev).norm() > alpha) ++clusters;
    prev = hit;
    have_prev = true;
  }
  return clusters;
}

TEST(Gait, LaserFromBehindSeesTwoLegClustersMostOfTheTime) {
  // The following robot's view: a laser 1.8 m behind a person walking at the scenarios' leader
  // speed (0.45 m/s) and at a normal 1 m/s.
  for (double v : {0.45, 1.0}) {
    GaitParams p;
    Gait g(p, {0, 0}, 0.0);
    const double dt = 0.0125;
    double x = 0.0;
    int frames = 0, two = 0, one = 0;
    for (double t = 0; t < 12.0; t += dt) {
      x += v * dt;
      g.Step(dt, {x, 0}, 0.0, v);
      if (t < 2.0) continue;
      const int n = LaserClusters(g, {x - 1.8, 0.0}, 0.13);
      ++frames;
      two += n == 2;
      one += n == 1;
    }
    EXPECT_GE(static_cast<double>(two) / frames, 0.5) << "v=" << v;
    EXPECT_GT(one, 0) << "the legs never merged in the scan, v=" << v;
    std::printf("laser 1.8 m behind, v=%.2f m/s: 2 clusters in %.0f%% of scans, 1 cluster in %.0f%%\n", v,
                100.0 * two / frames, 100.0 * one / frames);
  }
}

TEST(Gait, SwingLegFasterThanBody) {
  const WalkStats s = Walk(1.0, 5.0);
  // Eased swing covers two step lengths per step: peak ~pi times body speed, mean 2x.
  EXPECT_GT(s.max_leg_speed, 2.0);
  EXPECT_LT(s.max_leg_speed, 3.5);
}

TEST(Gait, StepFrequencyRisesWithSpeed) {
  GaitParams p;
  EXPECT_NEAR(StepFrequencyHz(p, 1.0), 1.0 / 0.62, 1e-12);
  EXPECT_LT(StepFrequencyHz(p, 0.8), StepFrequencyHz(p, 1.2));
  EXPECT_LT(StepFrequencyHz(p, 1.2), StepFrequencyHz(p, 1.6));
  EXPECT_EQ(StepFrequencyHz(p, 0.0), p.min_step_hz);
  const long slow = Walk(0.8, 10.0).steps, fast = Walk(1.4, 10.0).steps;
  EXPECT_GT(fast, slow);
  EXPECT_NEAR(static_cast<double>(fast), 10.0 * StepFrequencyHz(p, 1.4), 1.5);
}

TEST(Gait, StandingLegsStillSideBySide) {
  GaitParams p;
  Gait g(p, {1, 2}, M_PI / 2);
  for (int i = 0; i < 200; ++i) g.Step(0.01, {1, 2}, M_PI / 2, 0.0);
  EXPECT_FALSE(g.Stepping());
  EXPECT_NEAR(g.Legs()[0].center.x(), 1.0 - 0.1, 1e-12);  // left of a north-facing body is west
  EXPECT_NEAR(g.Legs()[1].center.x(), 1.0 + 0.1, 1e-12);
  EXPECT_EQ(g.Legs()[0].velocity.norm(), 0.0);
  EXPECT_EQ(g.Legs()[1].velocity.norm(), 0.0);
}

TEST(Gait, StopsWithClosingStepsThenStandsStill) {
  GaitParams p;
  Gait g(p, {0, 0}, 0.0);
  double x = 0.0;
  for (int i = 0; i < 300; ++i) {
    x += 0.01;
    g.Step(0.01, {x, 0}, 0.0, 1.0);
  }
  ASSERT_TRUE(g.Stepping());
  for (int i = 0; i < 300; ++i) g.Step(0.01, {x, 0}, 0.0, 0.0);
  EXPECT_FALSE(g.Stepping());
  EXPECT_NEAR(g.Legs()[0].center.x(), x, 1e-9);
  EXPECT_NEAR(g.Legs()[1].center.x(), x, 1e-9);
  EXPECT_NEAR((g.Legs()[0].center - g.Legs()[1].center).norm(), p.hip_width_m, 1e-9);
}

}  // namespace
}  // namespace mwf::agents
