#include "sim/sensors/laser_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf::sim {
namespace {

// A 10 m × 6 m box [-4, 6] × [-3, 3] around the origin.
world::Geometry Box() {
  world::Geometry g;
  g.walls.push_back({{{-4, -3}, {6, -3}, {6, 3}, {-4, 3}}, true, "w"});
  return g;
}

LaserConfig Exact() {
  LaserConfig c;
  c.noise = RangeNoise::kNone;
  c.quantum_m = 0.0;
  return c;
}

TEST(LaserModel, BeamCountAndAngles) {
  LaserConfig c;
  EXPECT_EQ(c.beam_count(), 1081);
  LaserModel laser(c, Rng(1, "laser"));
  const LaserScan s = laser.EmptyScan(0.5);
  EXPECT_NEAR(s.angle_min, -135.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(s.angle_max, 135.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(s.angle_increment, 0.25 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.scan_time_s, 0.025);
  EXPECT_DOUBLE_EQ(s.range_min, 0.1);
  EXPECT_DOUBLE_EQ(s.range_max, 30.0);
  LaserConfig coarse;
  coarse.fov_deg = 180.0;
  coarse.resolution_deg = 1.0;
  EXPECT_EQ(coarse.beam_count(), 181);
}

TEST(LaserModel, HandComputedRangesInABox) {
  PhysicsWorld world(Box());
  LaserModel laser(Exact(), Rng(1, "laser"));
  LaserScan scan;
  std::vector<BeamLabel> labels;
  laser.Scan(world, {0, 0, 0}, 0.0, &scan, &labels);
  ASSERT_EQ(scan.size(), 1081u);
  ASSERT_FALSE(CheckScanConsistency(scan).has_value());
  EXPECT_NEAR(scan.ranges[540], 6.0, 1e-5);  // straight ahead: wall x = 6
  EXPECT_NEAR(scan.ranges[900], 3.0, 1e-5);  // +90°: wall y = 3
  EXPECT_NEAR(scan.ranges[180], 3.0, 1e-5);  // -90°: wall y = -3
  // +45°: x = 3 reaches y = 3 first, range 3·√2.
  EXPECT_NEAR(scan.ranges[720], 3.0 * std::sqrt(2.0), 1e-5);
  // +30°: hits x = 6 at y = 6·tan30 = 3.46 > 3, so the top wall: r = 3 / sin30 = 6.
  EXPECT_NEAR(scan.ranges[660], 6.0, 1e-5);
  // -135° (beam 0): the corner direction (-3,-3) is inside the box, r = 3√2.
  EXPECT_NEAR(scan.ranges[0], 3.0 * std::sqrt(2.0), 1e-5);
  // +10°: x = 6 at y = 1.058, r = 6 / cos10.
  EXPECT_NEAR(scan.ranges[580], 6.0 / std::cos(10.0 * M_PI / 180.0), 1e-5);
  for (const auto& l : labels) EXPECT_EQ(l.kind, HitKind::kStatic);
}

TEST(LaserModel, MountedPoseAndRotation) {
  PhysicsWorld world(Box());
  LaserModel laser(Exact(), Rng(1, "laser"));
  LaserScan scan;
  std::vector<BeamLabel> labels;
  laser.Scan(world, {1.0, 0.5, M_PI / 2}, 0.0, &scan, &labels);  // facing +y from (1, 0.5)
  EXPECT_NEAR(scan.ranges[540], 2.5, 1e-5);
  EXPECT_NEAR(scan.ranges[180], 5.0, 1e-5);  // right = +x: wall x = 6
  EXPECT_NEAR(scan.ranges[900], 5.0, 1e-5);  // left = -x: wall x = -4
}

TEST(LaserModel, SolidsAndPosts) {
  world::Geometry g = Box();
  g.solids.push_back({"cabinet", {{2, -0.5}, {3, -0.5}, {3, 0.5}, {2, 0.5}}});
  // A concave L-shaped solid behind the laser (edge loop): its near face at x = -2.
  g.solids.push_back({"L", {{-3, -1}, {-2, -1}, {-2, 1}, {-2.5, 1}, {-2.5, 0}, {-3, 0}}});
  g.posts.push_back({"leg", {0, 2}, 0.02});
  PhysicsWorld world(g);
  LaserModel laser(Exact(), Rng(1, "laser"));
  LaserScan scan;
  std::vector<BeamLabel> labels;
  laser.Scan(world, {0, 0, 0}, 0.0, &scan, &labels);
  EXPECT_NEAR(scan.ranges[540], 2.0, 1e-5);   // cabinet face
  EXPECT_NEAR(scan.ranges[900], 1.98, 1e-5);  // post at (0, 2), radius 0.02
  laser.Scan(world, {0, 0, M_PI}, 0.0, &scan, &labels);
  EXPECT_NEAR(scan.ranges[540], 2.0, 1e-5);   // L face at x = -2
}

TEST(LaserModel, NoReturnBeyondRangeIsInfinity) {
  world::Geometry g;
  g.walls.push_back({{{40, -100}, {40, 100}}, false, "w"});  // 40 m away: out of range
  g.walls.push_back({{{-5, -100}, {-5, 100}}, false, "w"});
  PhysicsWorld world(g);
  LaserModel laser(Exact(), Rng(1, "laser"));
  LaserScan scan;
  std::vector<BeamLabel> labels;
  laser.Scan(world, {0, 0, 0}, 0.0, &scan, &labels);
  EXPECT_TRUE(std::isinf(scan.ranges[540]) && scan.ranges[540] > 0);
  EXPECT_FALSE(scan.IsValid(540));
  EXPECT_EQ(labels[540].kind, HitKind::kNothing);
  EXPECT_NEAR(scan.ranges[0], 5.0 / std::cos(M_PI / 4), 1e-5);  // -135°: hits x = -5
}

TEST(LaserModel, NoiseBoundsAndQuantisation) {
  LaserConfig c;  // gaussian3sigma, ±30 mm to 10 m, ±50 mm beyond, 1 mm
  LaserModel laser(c, Rng(7, "laser"));
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double e = laser.Measure(5.0) - 5.0;
    EXPECT_LE(std::abs(e), 0.030 + 1e-6);
    const double mm = (5.0 + e) * 1000.0;
    EXPECT_NEAR(mm, std::round(mm), 1e-3);
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.0005);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.010, 0.0007);  // σ = bound / 3 (1 mm quantisation adds little)
  double far_max = 0;
  for (int i = 0; i < n; ++i) far_max = std::max(far_max, std::abs(laser.Measure(20.0) - 20.0));
  EXPECT_LE(far_max, 0.050 + 1e-6);
  EXPECT_GT(far_max, 0.035);
}

TEST(LaserModel, PersonLegsCarryTheirLabels) {
  PhysicsWorld world(Box());
  agents::PersonState p;
  p.id = 2;
  p.legs[0].center = {2.0, 0.1};
  p.legs[1].center = {2.0, -0.1};
  p.legs[0].radius_m = p.legs[1].radius_m = 0.06;
  world.MoveLegsTo({p}, 0.005);
  LaserModel laser(Exact(), Rng(1, "laser"));
  LaserScan scan;
  std::vector<BeamLabel> labels;
  laser.Scan(world, {0, 0, 0}, 0.0, &scan, &labels);
  // Beam at +2.86° (index 540 + 11.44) passes (2, 0.1): left leg; -2.86° the right one.
  const int left = 540 + static_cast<int>(std::lround(std::atan2(0.1, 2.0) * 180 / M_PI / 0.25));
  const int right = 1080 - left;
  EXPECT_EQ(labels[static_cast<std::size_t>(left)], BeamLabel::Person(2, 0));
  EXPECT_EQ(labels[static_cast<std::size_t>(right)], BeamLabel::Person(2, 1));
  EXPECT_NEAR(scan.ranges[static_cast<std::size_t>(left)], std::hypot(2.0, 0.1) - 0.06, 2e-3);
  EXPECT_EQ(labels[540].kind, HitKind::kStatic);  // between the legs: the far wall
  int person_beams = 0;
  for (const auto& l : labels) person_beams += l.kind == HitKind::kPerson;
  EXPECT_GT(person_beams, 10);
  EXPECT_LT(person_beams, 30);
}

TEST(LaserModel, DecimateTo541Beams) {
  LaserModel laser(Exact(), Rng(1, "laser"));
  PhysicsWorld world(Box());
  LaserScan scan;
  std::vector<BeamLabel> labels;
  laser.Scan(world, {0, 0, 0}, 1.0, &scan, &labels);
  const LaserScan half = DecimateScan(scan, 2);
  ASSERT_EQ(half.size(), 541u);
  EXPECT_NEAR(half.angle_increment, 0.5 * M_PI / 180, 1e-15);
  EXPECT_DOUBLE_EQ(half.angle_max, scan.angle_max);
  EXPECT_FALSE(CheckScanConsistency(half).has_value());
  EXPECT_EQ(half.ranges[270], scan.ranges[540]);
  EXPECT_EQ(DecimateLabels(labels, 2).size(), 541u);
}

TEST(LaserConfigLoad, ReadsAndValidates) {
  auto doc = config::LoadString("fov_deg: 180\nresolution_deg: 0.5\nnoise: uniform\nlaser_in_base: {x: 0.1, theta: 0.5}\n", "t.yaml");
  config::MapReader r(doc.root, doc.file);
  const LaserConfig c = LoadLaserConfig(r);
  EXPECT_EQ(c.beam_count(), 361);
  EXPECT_EQ(c.noise, RangeNoise::kUniform);
  EXPECT_DOUBLE_EQ(c.laser_in_base.theta, 0.5);
  auto bad = config::LoadString("fov_deg: 270\nresolution_deg: 0.7\n", "b.yaml");
  config::MapReader rb(bad.root, bad.file);
  EXPECT_THROW(LoadLaserConfig(rb), config::ConfigError);
  // A spacing giving more than kMaxLaserBeams beams is refused (1e-6° would be 270 million beams).
  for (const char* tiny : {"1e-6", "1e-300"}) {
    auto many = config::LoadString(std::string("fov_deg: 270\nresolution_deg: ") + tiny + "\n", "m.yaml");
    config::MapReader rm(many.root, many.file);
    try {
      LoadLaserConfig(rm);
      ADD_FAILURE() << tiny;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("at most 100000 beams"), std::string::npos) << e.what();
    }
  }
  auto unknown = config::LoadString("fov: 270\n", "u.yaml");
  config::MapReader ru(unknown.root, unknown.file);
  EXPECT_THROW(LoadLaserConfig(ru), config::ConfigError);
}

}  // namespace
}  // namespace mwf::sim

namespace mwf::sim {
namespace {

// Edge effects: in a long corridor seen along its axis, far wall beams meet the walls at grazing
// incidence and drop out; in front of a wall, a post's edge beams report points between the post
// and the wall. Both only when turned on, and deterministic per seed.
TEST(LaserModel, EdgeEffectsDropGrazingBeamsAndMixEdges) {
  world::Geometry g;
  g.walls.push_back({{{-1, -1}, {29, -1}, {29, 1}, {-1, 1}}, true, "corridor"});
  g.posts.push_back({"post", {3.0, 0.0}, 0.1});
  PhysicsWorld world(g);
  const auto run = [&](double dropout, double mixed, std::uint64_t seed) {
    LaserConfig c = Exact();
    c.grazing_dropout_max = dropout;
    c.mixed_pixel_probability = mixed;
    LaserModel laser(c, Rng(seed, "laser"));
    LaserScan scan;
    std::vector<BeamLabel> labels;
    laser.Scan(world, {0, 0, 0}, 0.0, &scan, &labels);
    return std::make_pair(scan, labels);
  };
  const auto [off, off_labels] = run(0.0, 0.0, 1);
  const auto [on, on_labels] = run(1.0, 1.0, 1);
  int grazing_lost = 0, mixed = 0;
  for (std::size_t i = 0; i < on.size(); ++i) {
    ASSERT_TRUE(std::isfinite(off.ranges[i]));  // closed corridor: every beam hits
    const Eigen::Vector2d p = off.Point(i);
    if (!std::isfinite(on.ranges[i])) {
      EXPECT_EQ(on_labels[i].kind, HitKind::kNothing);
      // Incidence on the side walls: tan θ = x / 1 m; dropouts only beyond 70°.
      if (std::abs(p.y()) > 0.99) {
        EXPECT_GT(std::abs(p.x()), std::tan(70.0 * M_PI / 180.0) - 0.1);
      }
      grazing_lost += std::abs(p.x()) > 10.0;
    } else if (std::abs(on.ranges[i] - off.ranges[i]) > 1e-6) {
      ++mixed;  // a veiling point between the post's edge and the wall behind it
      EXPECT_GT(on.ranges[i], off.ranges[i]);
    }
  }
  EXPECT_GT(grazing_lost, 20);
  EXPECT_GE(mixed, 2);  // both edges of the post
  EXPECT_EQ(run(1.0, 1.0, 1).first.ranges, on.ranges);
}

}  // namespace
}  // namespace mwf::sim
