#include "sim/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/engine/output_hash.hpp"
#include "sim/engine/scripted_driver.hpp"

namespace mwf::sim {
namespace {

// A 12 m × 4 m room [-2, 10] × [-2, 2] with a post at (4, 1.5).
world::Geometry Room() {
  world::Geometry g;
  g.name = "room";
  g.walls.push_back({{{-2, -2}, {10, -2}, {10, 2}, {-2, 2}}, true, "outer"});
  g.posts.push_back({"post", {4, 1.5}, 0.02});
  return g;
}

// A walker crossing the room in front of the robot from (3, -1.5) to (3, 1.5) and back.
agents::PersonSpec Walker() {
  agents::PersonSpec p;
  p.name = "walker";
  p.start = {3, -1.5, M_PI / 2};
  p.route = {{{3, 1.5}, 0.0, 0.0}, {{3, -1.5}, 0.0, 0.0}};
  p.speed_mps = 1.0;
  p.yield_distance_m = 0.0;
  return p;
}

// Records stamps and the order of outputs.
struct Recorder : SimObserver {
  std::vector<double> scan_stamps, odom_stamps;
  std::vector<char> order;
  ScanFrame last;
  int person_beams = 0;
  void OnOdometry(const Odometry& o) override {
    odom_stamps.push_back(o.stamp_s);
    order.push_back('o');
  }
  void OnScan(const ScanFrame& f) override {
    scan_stamps.push_back(f.scan.stamp_s);
    order.push_back('s');
    last = f;
    for (const auto& l : f.labels) person_beams += l.kind == HitKind::kPerson;
  }
};

TEST(Simulation, SensorRatesAndTimeOrder) {
  Simulation sim(Room(), {}, {0, 0, 0}, SimConfig{}, 1);
  Recorder rec;
  sim.AddObserver(&rec);
  sim.RunUntil(1.0);
  EXPECT_DOUBLE_EQ(sim.time_s(), 1.0);
  ASSERT_EQ(rec.scan_stamps.size(), 40u);
  ASSERT_EQ(rec.odom_stamps.size(), 50u);
  EXPECT_EQ(rec.scan_stamps.front(), 0.0);
  for (std::size_t i = 1; i < rec.scan_stamps.size(); ++i)
    EXPECT_NEAR(rec.scan_stamps[i] - rec.scan_stamps[i - 1], 0.025, 1e-12);
  for (std::size_t i = 1; i < rec.odom_stamps.size(); ++i)
    EXPECT_NEAR(rec.odom_stamps[i] - rec.odom_stamps[i - 1], 0.02, 1e-12);
  // At t = 0 and 0.1 both are due: odometry first.
  EXPECT_EQ(rec.order[0], 'o');
  EXPECT_EQ(rec.order[1], 's');
  EXPECT_EQ(rec.last.scan.size(), 1081u);
  EXPECT_EQ(rec.last.labels.size(), 1081u);
}

TEST(Simulation, ScanSeesTheRoomFromTheMountedLaser) {
  SimConfig c;
  c.laser.noise = RangeNoise::kNone;
  Simulation sim(Room(), {}, {0, 0, 0}, c, 1);
  Recorder rec;
  sim.AddObserver(&rec);
  sim.Step();
  // Laser at x = 0.20 on the base: 9.8 m to the far wall, 2 m to each side wall.
  EXPECT_NEAR(rec.last.scan.ranges[540], 9.8, 1e-3);
  EXPECT_NEAR(rec.last.scan.ranges[900], 2.0, 1e-3);
  EXPECT_NEAR(rec.last.truth.laser_pose.x, 0.2, 1e-9);
}

TEST(Simulation, PersonInViewGetsPersonLabels) {
  SimConfig c;
  c.laser.noise = RangeNoise::kNone;
  Simulation sim(Room(), {Walker()}, {0, 0, 0}, c, 3);
  Recorder rec;
  sim.AddObserver(&rec);
  sim.RunUntil(1.5);  // the walker is near the centre line after ~1.5 s
  EXPECT_GT(rec.person_beams, 0);
  bool id_ok = true;
  for (const auto& l : rec.last.labels)
    if (l.kind == HitKind::kPerson) id_ok = id_ok && l.person_id == 1 && (l.leg == 0 || l.leg == 1);
  EXPECT_TRUE(id_ok);
  ASSERT_EQ(rec.last.truth.people.size(), 1u);
  // Every person-labelled beam ends on one of that person's legs.
  const auto& person = rec.last.truth.people[0];
  for (std::size_t i = 0; i < rec.last.labels.size(); ++i) {
    const auto& l = rec.last.labels[i];
    if (l.kind != HitKind::kPerson) continue;
    const Eigen::Vector2d p = rec.last.truth.laser_pose.Transform(rec.last.scan.Point(i));
    const auto& leg = person.legs[static_cast<std::size_t>(l.leg)];
    EXPECT_NEAR((p - leg.center).norm(), leg.radius_m, 2e-3);
  }
}

// Commands full speed ahead on every scan.
struct Forward : SimObserver {
  Simulation* sim;
  explicit Forward(Simulation* s) : sim(s) {}
  void OnScan(const ScanFrame&) override { sim->Command({1.3, 0, 0}); }
};

TEST(Simulation, WallStopsTheRobotAndCountsTheContact) {
  Simulation sim(Room(), {}, {0, 0, 0}, SimConfig{}, 1);
  Forward fwd(&sim);
  sim.AddObserver(&fwd);
  sim.RunUntil(15.0);
  const double front = sim.robot().pose().x + sim.config().robot.length_m / 2;
  EXPECT_LT(front, 10.0 + 0.01);
  EXPECT_GT(front, 10.0 - 0.05);
  EXPECT_GE(sim.world().contacts().static_begun, 1);
}

TEST(Simulation, StandingPersonStopsTheRobot) {
  agents::PersonSpec still;
  still.name = "still";
  still.start = {3, 0, M_PI};  // no route: stands, legs at (3, ±0.1)
  still.yield_distance_m = 0.0;
  Simulation sim(Room(), {still}, {0, 0, 0}, SimConfig{}, 1);
  Forward fwd(&sim);
  sim.AddObserver(&fwd);
  sim.RunUntil(6.0);
  const double front = sim.robot().pose().x + sim.config().robot.length_m / 2;
  const double leg_back = sim.people()[0].legs[0].center.x() - sim.people()[0].legs[0].radius_m;
  EXPECT_LT(front, leg_back + 0.02);
  EXPECT_GT(front, leg_back - 0.1);
  EXPECT_GE(sim.world().contacts().person_begun, 1);
  EXPECT_EQ(sim.world().contacts().static_begun, 0);
}

TEST(Simulation, PersonWhoLeavesTheWorldIsNeitherSeenNorTouched) {
  agents::PersonSpec leaver;  // walks 1 m to (3, 0), straight in front of the robot, then leaves
  leaver.name = "leaver";
  leaver.start = {3, -1.0, M_PI / 2};
  leaver.route = {{{3, 0}, 0.0, 0.0}};
  leaver.yield_distance_m = 0.0;
  leaver.leaves_at_end = true;
  SimConfig c;
  c.laser.noise = RangeNoise::kNone;
  Simulation sim(Room(), {leaver}, {0, 0, 0}, c, 1);
  Recorder rec;
  sim.AddObserver(&rec);
  sim.RunUntil(1.0);
  EXPECT_GT(rec.person_beams, 0);  // seen while walking
  sim.RunUntil(5.0);               // route done after about 2.5 s
  ASSERT_TRUE(sim.people()[0].gone);
  rec.person_beams = 0;
  Forward fwd(&sim);  // drive through where it stood
  sim.AddObserver(&fwd);
  sim.RunUntil(9.0);
  EXPECT_EQ(rec.person_beams, 0);
  EXPECT_GT(sim.robot().pose().x, 3.5);
  EXPECT_EQ(sim.world().contacts().person_begun, 0);
}

TEST(Simulation, CommandTimeoutStopsTheRobot) {
  Simulation sim(Room(), {}, {0, 0, 0}, SimConfig{}, 1);
  for (int i = 0; i < 200; ++i) {  // 1 s of commands at 200 Hz
    sim.Command({0.5, 0, 0});
    sim.Step();
  }
  EXPECT_NEAR(sim.robot().velocity().vx, 0.5, 1e-3);
  sim.RunUntil(1.0 + 0.25);
  EXPECT_NEAR(sim.robot().velocity().vx, 0.5, 1e-3);  // still within the timeout
  sim.RunUntil(2.0);
  EXPECT_NEAR(sim.robot().velocity().vx, 0.0, 1e-6);
}

// Drives the same short scripted run (robot follows commands, a walker crosses) and hashes it.
std::uint64_t HashRun(std::uint64_t seed, long* scans, bool people = true) {
  std::vector<agents::PersonSpec> specs;
  if (people) specs.push_back(Walker());
  Simulation sim(Room(), specs, {0, 0, 0}, SimConfig{}, seed);
  OutputHash hash;
  sim.AddObserver(&hash);
  while (sim.time_s() < 3.0) {
    sim.Command({0.4, 0, 0.3 * std::sin(sim.time_s())});
    sim.Step();
  }
  if (scans) *scans = hash.scans();
  return hash.value();
}

TEST(Simulation, DeterministicOutputsHashToAConstant) {
  long scans = 0;
  const std::uint64_t a = HashRun(42, &scans);
  EXPECT_EQ(scans, 120);
  EXPECT_EQ(a, HashRun(42, nullptr));
  EXPECT_NE(a, HashRun(43, nullptr));
  // Without people (whose gait belongs to agents/) the hash covers robot, physics, laser and
  // odometry only; it changes only when their behaviour does (as in Box2D's determinism test).
  const std::uint64_t b = HashRun(42, nullptr, false);
  EXPECT_EQ(b, 0xca482991eda1207eull) << "hash 0x" << std::hex << b;
}

TEST(ScriptedDriver, FollowsTheRouteToItsEnd) {
  scenario::RobotRoute route;
  route.waypoints = {{{6, 0}, 0.0, 0.0}, {{6, 1}, 0.0, 0.0}, {{1, 1}, 0.0, 0.0}};
  SimConfig c;
  Simulation sim(Room(), {}, {0, 0, 0}, c, 1);
  ScriptedDriver driver(route, {0, 0, 0}, c.robot, c.driver);
  driver.Attach(&sim);
  sim.AddObserver(&driver);
  double max_speed = 0.0, max_dev = 0.0;
  while (sim.time_s() < 80.0 && !driver.Done()) {
    sim.Step();
    max_speed = std::max(max_speed, std::abs(sim.robot().velocity().vx));
    const Pose2 p = sim.robot().pose();
    // Distance to the polyline (segments along y = 0, x = 6, y = 1).
    double d = std::abs(p.y);
    if (p.x > 5.0) d = std::min(d, std::abs(p.x - 6.0));
    if (p.y > 0.5) d = std::min(d, std::abs(p.y - 1.0));
    max_dev = std::max(max_dev, d);
  }
  EXPECT_TRUE(driver.Done());
  EXPECT_LT((sim.robot().pose().Translation() - Eigen::Vector2d(1, 1)).norm(), 0.15);
  EXPECT_LE(max_speed, route.cruise_speed_mps + 0.05);
  EXPECT_LT(max_dev, 0.25);
  EXPECT_EQ(sim.world().contacts().static_begun, 0);
}

TEST(SimConfigLoad, ReadsSectionsAndRejectsBadRates) {
  auto doc = config::LoadString("laser: {rate_hz: 20}\nodometry: {rate_hz: 100}\nperception: {alpha: 1}\n", "p.yaml");
  const SimConfig c = LoadSimConfig(doc.root, doc.file, {});
  EXPECT_DOUBLE_EQ(c.laser.rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(c.odometry.rate_hz, 100.0);
  auto bad = config::LoadString("laser: {rate_hz: 30}\n", "b.yaml");
  EXPECT_THROW(LoadSimConfig(bad.root, bad.file, {}), config::ConfigError);
  auto unknown = config::LoadString("laser: {fov: 270}\n", "u.yaml");
  EXPECT_THROW(LoadSimConfig(unknown.root, unknown.file, {}), config::ConfigError);
  // Round trip of the resolved configuration.
  SimConfig d;
  d.laser.fov_deg = 180;
  d.odometry.drift_mean_rad_per_m = 0.01;
  const SimConfig e = LoadSimConfig(SimConfigToYaml(d), "rt", {});
  EXPECT_EQ(e.laser.fov_deg, 180);
  EXPECT_EQ(e.odometry.drift_mean_rad_per_m, 0.01);
}

}  // namespace
}  // namespace mwf::sim
