#include "sim/physics/beam_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/types/rng.hpp"
#include "sim/physics/physics_world.hpp"

namespace mwf::sim {
namespace {

world::Geometry Clutter() {
  world::Geometry g;
  g.walls.push_back({{{-5, -4}, {12, -4}, {12, 4}, {-5, 4}}, true, "outer"});
  g.walls.push_back({{{2, -4}, {2, -1}, {4, -1}}, false, "inner"});
  g.solids.push_back({"box", {{6, 1}, {7, 1}, {7, 2}, {6, 2}}});
  g.solids.push_back({"ell", {{-3, 1}, {-2, 1}, {-2, 3}, {-2.5, 3}, {-2.5, 1.5}, {-3, 1.5}}});
  for (int i = 0; i < 6; ++i) g.posts.push_back({"post", {8.0 + 0.5 * i, -2.0}, 0.015});
  return g;
}

TEST(BeamSweep, SegmentAndCircleByHand) {
  const BeamFan fan(-M_PI / 2, M_PI / 4, 5);  // -90, -45, 0, 45, 90 degrees
  std::vector<double> r(5, 10.0);
  std::vector<std::uintptr_t> tags(5, 0);
  SweepSegments(fan, {0, 0, 0}, 10.0, {{{2, -5}, {2, 5}, 7}}, r.data(), tags.data());
  EXPECT_EQ(r[0], 10.0);
  EXPECT_NEAR(r[1], 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r[2], 2.0, 1e-12);
  EXPECT_NEAR(r[3], 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(tags[2], 7u);
  SweepCircles(fan, {0, 0, 0}, 10.0, {{{1, 0}, 0.5, 9}, {{0, 3}, 1.0, 4}}, r.data(), tags.data());
  EXPECT_NEAR(r[2], 0.5, 1e-12);
  EXPECT_EQ(tags[2], 9u);
  EXPECT_NEAR(r[4], 2.0, 1e-12);
  // A rotated sensor behind the wall sees it through the ±180° seam.
  std::vector<double> r2(5, 10.0);
  SweepSegments(fan, {4, 0, M_PI}, 10.0, {{{2, -5}, {2, 5}, 7}}, r2.data(), tags.data());
  EXPECT_NEAR(r2[2], 2.0, 1e-12);
}

TEST(BeamSweep, FullCircleFanWrapsAround) {
  const BeamFan fan(-M_PI, 2 * M_PI / 360, 360);  // 360 beams, 1°
  std::vector<double> r(360, 30.0);
  std::vector<std::uintptr_t> tags(360, 0);
  SweepSegments(fan, {0, 0, 0}, 30.0, {{{-1, 1}, {-1, -1}, 1}}, r.data(), tags.data());  // behind
  EXPECT_NEAR(r[0], 1.0, 1e-12);    // -180°
  EXPECT_NEAR(r[359], 1.0 / std::cos(M_PI / 180), 1e-12);  // +179°
  EXPECT_NEAR(r[180], 30.0, 0.0);   // straight ahead: nothing
}

// The sweep gives the same first hits as one Box2D ray cast per beam.
TEST(BeamSweep, MatchesBox2DRayCasts) {
  PhysicsWorld world(Clutter());
  agents::PersonState p;
  p.id = 1;
  p.legs[0].center = {5, 0.1};
  p.legs[1].center = {5.1, -0.15};
  world.MoveLegsTo({p}, 0.005);
  const BeamFan fan(-0.75 * M_PI, 0.25 * M_PI / 180, 1081);
  Rng rng(3, "poses");
  int compared = 0, label_mismatch = 0, range_mismatch = 0, tangent_mismatch = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Pose2 pose{rng.Uniform(-4.5, 11.5), rng.Uniform(-3.5, 3.5), rng.Uniform(-M_PI, M_PI)};
    std::vector<double> ranges;
    std::vector<BeamLabel> labels;
    world.CastScan(fan, pose, 30.0, &ranges, &labels);
    for (int k = 0; k < fan.count(); ++k) {
      const Eigen::Vector2d dir = Eigen::Vector2d(std::cos(pose.theta + fan.angle_min() + k * fan.increment()),
                                                  std::sin(pose.theta + fan.angle_min() + k * fan.increment()));
      const RayHit hit = world.CastRay(pose.Translation(), dir, 30.0);
      const auto ku = static_cast<std::size_t>(k);
      ASSERT_EQ(hit.hit, labels[ku].kind != HitKind::kNothing) << "trial " << trial << " beam " << k;
      if (!hit.hit) continue;
      // Box2D works in float: beams grazing a wall differ by more than the float resolution, and
      // beams tangent to a 15 mm post may hit it in one and pass it in the other.
      const double err = std::abs(hit.range_m - ranges[ku]);
      range_mismatch += err > 2e-4;
      tangent_mismatch += err > 0.01;
      label_mismatch += !(hit.label == labels[ku]);
      ++compared;
    }
  }
  EXPECT_GT(compared, 40000);
  EXPECT_LE(label_mismatch, 5);
  EXPECT_LE(range_mismatch, compared / 1000);
  EXPECT_LE(tangent_mismatch, 4);  // only where two shapes meet within float precision
}

}  // namespace
}  // namespace mwf::sim
