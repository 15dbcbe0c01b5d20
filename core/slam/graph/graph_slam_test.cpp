#include "core/slam/graph/graph_slam.hpp"
#include "core/slam/graph/local_trajectory_builder.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "bench/eval/trajectory_error.hpp"
#include "core/slam/graph/testing/ray_caster.hpp"
#include "core/types/rng.hpp"

namespace mwf::slam::graph {
namespace {

using testing::AddBox;
using testing::Segment;

// A ring corridor (3 m wide) around a block of rooms, with niches and pillars along it.
std::vector<Segment> RingWorld() {
  std::vector<Segment> w;
  AddBox(w, 0, 0, 20, 14);
  AddBox(w, 3, 3, 17, 11);
  for (const double x : {6.0, 11.0, 14.5}) AddBox(w, x, 0.0, x + 0.4, 0.6);
  for (const double x : {5.0, 9.5, 13.0}) AddBox(w, x, 13.3, x + 0.7, 14.0);
  for (const double y : {5.0, 8.5}) AddBox(w, 0.0, y, 0.5, y + 0.5);
  for (const double y : {4.0, 7.0, 9.5}) AddBox(w, 19.4, y, 20.0, y + 0.3);
  AddBox(w, 8.0, 1.3, 8.3, 1.6);
  return w;
}

// Ground-truth path: loops around the ring centre line (1.5 m from the outer wall), 0.1 m steps,
// turning on the spot in 10° steps at the corners.
std::vector<Pose2> RingPath(double laps) {
  const std::vector<Eigen::Vector2d> corners = {{1.5, 1.5}, {18.5, 1.5}, {18.5, 12.5}, {1.5, 12.5}};
  std::vector<Pose2> path;
  Pose2 cur{1.5, 1.5, 0.0};
  const double length = laps * 2 * (17.0 + 11.0);
  double travelled = 0;
  for (int leg = 0; travelled < length; ++leg) {
    const Eigen::Vector2d b = corners[(leg + 1) % 4];
    const double heading = std::atan2(b.y() - cur.y, b.x() - cur.x);
    for (int k = 1; k <= 9; ++k) path.push_back({cur.x, cur.y, WrapAngle(cur.theta + (heading - cur.theta) * k / 9.0)});
    cur.theta = heading;
    const double d = (b - cur.Translation()).norm();
    for (double s = 0.1; s <= d + 1e-9 && travelled < length; s += 0.1, travelled += 0.1) {
      path.push_back({cur.x + s * std::cos(heading), cur.y + s * std::sin(heading), heading});
    }
    cur = path.back();
  }
  return path;
}

struct RunResult {
  std::vector<Pose2> truth, odom, estimate;
  SlamStats stats;
  OccupancyGrid map;
};

GraphSlamConfig TestConfig() {
  GraphSlamConfig c;
  c.submaps.num_range_data = 25;
  c.map_resolution_m = 0.05;
  return c;
}

// Drives the path with drifting odometry (heading bias and noise) and runs graph SLAM on it.
RunResult RunSlam(const std::vector<Segment>& world, const std::vector<Pose2>& path, const GraphSlamConfig& config,
              double heading_bias_per_m, std::uint64_t seed) {
  RunResult r;
  GraphSlam slam(config);
  Rng rng(seed, "graph-slam-test-odom");
  Pose2 odom = path.front();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      Pose2 d = Between(path[i - 1], path[i]);
      const double dist = std::hypot(d.x, d.y);
      d.x *= 1.0 + 0.02 + rng.Normal(0, 0.01);
      d.theta += heading_bias_per_m * dist + rng.Normal(0, 0.002 + 0.01 * std::abs(d.theta));
      odom = odom * d;
    }
    const LaserScan scan = testing::MakeScan(world, path[i], 360, 1.5 * M_PI, 30.0, 0.1 * static_cast<double>(i));
    slam.AddScan(scan, Odometry{scan.stamp_s, odom, {}});
    r.truth.push_back(path[i]);
    r.odom.push_back(odom);
  }
  slam.Finish();
  for (const StampedPose& p : slam.Trajectory()) r.estimate.push_back(p.pose);
  r.stats = slam.Stats();
  r.map = slam.Map();
  return r;
}

double Stat(const SlamStats& s, const std::string& name) {
  for (const auto& [k, v] : s.values) {
    if (k == name) return v;
  }
  return -1;
}

TEST(GraphSlam, RingWorldLoopCloses) {
  const RunResult r = RunSlam(RingWorld(), RingPath(1.25), TestConfig(), 0.02, 1);
  ASSERT_EQ(r.estimate.size(), r.truth.size());
  const double odom_ate = eval::AlignedAteRmse(r.truth, r.odom);
  const double slam_ate = eval::AlignedAteRmse(r.truth, r.estimate);
  RecordProperty("odom_ate_m", std::to_string(odom_ate));
  RecordProperty("slam_ate_m", std::to_string(slam_ate));
  std::cout << "ring world: odometry ATE " << odom_ate << " m, graph SLAM ATE " << slam_ate << " m, loop closures "
            << Stat(r.stats, "loop_closures_accepted") << "\n";
  EXPECT_GT(odom_ate, 1.0);
  EXPECT_LT(slam_ate, 0.1 * odom_ate);
  EXPECT_GT(Stat(r.stats, "loop_closures_accepted"), 0);
  EXPECT_GT(r.map.width, 0);
}

TEST(LocalTrajectoryBuilder, ScansBetweenMatchesArePlacedByOdometry) {
  // 40 Hz scans with match_interval_s = 0.1: every 4th is matched; the others take the odometry
  // increment from the last local pose and are never inserted.
  const auto world = RingWorld();
  GraphSlamConfig c = TestConfig();
  c.match_interval_s = 0.1;
  LocalTrajectoryBuilder local(c);
  Pose2 odom{1.5, 1.5, 0.0}, last_local;
  int matched = 0;
  for (int i = 0; i < 40; ++i) {
    const Pose2 truth{1.5 + 0.01 * i, 1.5, 0.0};
    const Pose2 prev_odom = odom;
    odom = {truth.x + 0.002 * i, truth.y, 0.001 * i};  // drifting odometry
    const double stamp = 0.025 * i;
    const LaserScan scan = testing::MakeScan(world, truth, 360, 1.5 * M_PI, 30.0, stamp);
    const auto r = local.AddRangeData(stamp, ScanToRangeData(scan, c.laser_in_base, c.preprocess), odom);
    if (i % 4 == 0) {
      EXPECT_TRUE(r.matched || i == 0) << i;
      matched += r.matched;
    } else {
      EXPECT_FALSE(r.matched) << i;
      EXPECT_FALSE(r.inserted) << i;
      const Pose2 expected = last_local * Between(prev_odom, odom);
      EXPECT_NEAR(r.local_pose.x, expected.x, 1e-12) << i;
      EXPECT_NEAR(r.local_pose.theta, expected.theta, 1e-12) << i;
    }
    last_local = r.local_pose;
  }
  EXPECT_EQ(matched, 9);
}

TEST(GraphSlam, FeaturelessCorridorStaysNearOdometry) {
  std::vector<Segment> world = {{{-100, -1}, {100, -1}}, {{-100, 1}, {100, 1}}};
  std::vector<Pose2> path;
  for (int i = 0; i < 150; ++i) path.push_back({0.1 * i, 0.0, 0.0});
  const RunResult r = RunSlam(world, path, TestConfig(), 0.0, 2);
  ASSERT_EQ(r.estimate.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    ASSERT_TRUE(std::isfinite(r.estimate[i].x) && std::isfinite(r.estimate[i].y) && std::isfinite(r.estimate[i].theta));
    // Along the corridor only odometry informs the estimate; across it the walls do.
    EXPECT_LT(std::abs(r.estimate[i].x - r.odom[i].x), 0.3) << i;
    EXPECT_LT(std::abs(r.estimate[i].y), 0.1) << i;
  }
}

TEST(GraphSlam, SameInputSameResult) {
  const auto path = RingPath(0.3);
  const RunResult a = RunSlam(RingWorld(), path, TestConfig(), 0.02, 3);
  const RunResult b = RunSlam(RingWorld(), path, TestConfig(), 0.02, 3);
  ASSERT_EQ(a.estimate.size(), b.estimate.size());
  for (std::size_t i = 0; i < a.estimate.size(); ++i) {
    ASSERT_EQ(a.estimate[i].x, b.estimate[i].x);
    ASSERT_EQ(a.estimate[i].theta, b.estimate[i].theta);
  }
  EXPECT_EQ(a.map.cells, b.map.cells);
}

// All submaps together are bounded (submaps.max_total_memory_mb) though each stays far below its own
// bound: a run whose submaps hold M MB runs through with a bound of M, and stops with an error naming
// the key and the size once they pass a bound of M / 2; grid_memory_mb reports M.
TEST(GraphSlam, AllSubmapsTogetherAreBoundedByTheTotalMemory) {
  const auto path = RingPath(0.5);
  GraphSlamConfig c = TestConfig();
  c.submaps.resolution_m = 0.01;
  const RunResult full = RunSlam(RingWorld(), path, c, 0.0, 1);
  const double total_mb = Stat(full.stats, "grid_memory_mb");
  ASSERT_GT(total_mb, 4.0) << "the run should need a few MB to make the bound meaningful";
  EXPECT_GT(Stat(full.stats, "submaps"), 4);
  c.submaps.max_total_memory_mb = total_mb;
  EXPECT_NO_THROW(RunSlam(RingWorld(), path, c, 0.0, 1));
  c.submaps.max_total_memory_mb = total_mb / 2;
  try {
    RunSlam(RingWorld(), path, c, 0.0, 1);
    FAIL() << "expected the total bound of " << total_mb / 2 << " MB to be exceeded";
  } catch (const GridMemoryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("beyond submaps.max_total_memory_mb = " + std::to_string(static_cast<int>(total_mb / 2))),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("submaps' grids hold"), std::string::npos) << what;
  }
}

TEST(GraphSlam, BadScansAreSkippedAndCounted) {
  GraphSlam slam(TestConfig());
  const auto world = RingWorld();
  LaserScan good = testing::MakeScan(world, Pose2{1.5, 1.5, 0}, 360, 1.5 * M_PI, 30.0, 1.0);
  slam.AddScan(good, Odometry{1.0, Pose2{1.5, 1.5, 0}, {}});
  LaserScan bad = good;
  bad.ranges.resize(bad.ranges.size() - 3);  // header no longer matches the range count
  bad.stamp_s = 2.0;
  slam.AddScan(bad, Odometry{2.0, Pose2{1.5, 1.5, 0}, {}});
  LaserScan old = good;
  old.stamp_s = 0.5;  // time going backwards
  slam.AddScan(old, Odometry{0.5, Pose2{1.5, 1.5, 0}, {}});
  EXPECT_EQ(Stat(slam.Stats(), "scans_skipped"), 2);
  EXPECT_EQ(slam.Trajectory().size(), 1u);
  EXPECT_EQ(slam.Name(), "graph");
}

TEST(GraphSlam, OdometryJumpIsCountedAndThePoseRecovered) {
  // Exact odometry that is re-based by a glitch at scan 40 (1000 km away, turned by 1 rad: the steps
  // after it are right again) and missing for scans 60 and 61; 10 Hz scans, all matched. The jump
  // and the gap are zero motion for the scan matcher, which finds the 0.1 m steps; the pose stays
  // on the truth and no grid grows toward the jumped odometry.
  const auto world = RingWorld();
  const std::vector<Pose2> path = RingPath(0.15);
  ASSERT_GT(path.size(), 80u);
  GraphSlam slam(TestConfig());
  const Pose2 glitch{1e6, -3e5, 1.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < path.size(); ++i) {
    Pose2 odom = i >= 40 ? glitch * path[i] : path[i];
    if (i == 60 || i == 61) odom = Pose2{nan, nan, nan};
    const LaserScan scan = testing::MakeScan(world, path[i], 360, 1.5 * M_PI, 30.0, 0.1 * static_cast<double>(i));
    slam.AddScan(scan, Odometry{scan.stamp_s, odom, {}});
  }
  slam.Finish();
  const SlamStats stats = slam.Stats();
  EXPECT_EQ(Stat(stats, "odom_jumps"), 1);
  EXPECT_EQ(Stat(stats, "odom_missing"), 2);
  EXPECT_EQ(Stat(stats, "scans_skipped"), 0);
  const std::vector<StampedPose> estimate = slam.Trajectory();
  ASSERT_EQ(estimate.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Pose2 e = Between(path[i], estimate[i].pose);
    EXPECT_LT(std::hypot(e.x, e.y), 0.05) << i;
    EXPECT_LT(std::abs(e.theta), 0.02) << i;
  }
  const OccupancyGrid map = slam.Map();
  EXPECT_LT(map.width * map.resolution_m, 100.0);
}

TEST(GraphSlam, OdometryJumpCrashFuzzCase) {
  // mwf slam on two scans, the second with odometry x = 1e9 (found by fuzzing): crashed in the
  // interpolator or allocated without bound; now a counted jump at the first scan's pose.
  GraphSlam slam(TestConfig());
  const auto world = RingWorld();
  double stamp = 0.0;
  for (const double x : {0.0, 1e9, 3e6, -1e300}) {
    stamp += 1.0;
    const LaserScan scan = testing::MakeScan(world, Pose2{1.5, 1.5, 0}, 360, 1.5 * M_PI, 30.0, stamp);
    slam.AddScan(scan, Odometry{stamp, Pose2{x, 0, 0}, {}});
  }
  slam.Finish();
  EXPECT_EQ(Stat(slam.Stats(), "odom_jumps"), 3);
  for (const StampedPose& p : slam.Trajectory()) EXPECT_LT(std::hypot(p.pose.x, p.pose.y), 0.05);
}

TEST(GraphSlam, OdometryMissingBeforeTheFirstScanIsSkipped) {
  // The local frame starts at the first odometry pose: earlier scans are dropped and counted.
  GraphSlam slam(TestConfig());
  const auto world = RingWorld();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const LaserScan a = testing::MakeScan(world, Pose2{1.5, 1.5, 0}, 360, 1.5 * M_PI, 30.0, 1.0);
  slam.AddScan(a, Odometry{1.0, Pose2{nan, 0, 0}, {}});
  const LaserScan b = testing::MakeScan(world, Pose2{1.5, 1.5, 0}, 360, 1.5 * M_PI, 30.0, 1.1);
  slam.AddScan(b, Odometry{1.1, Pose2{1.5, 1.5, 0}, {}});
  EXPECT_EQ(Stat(slam.Stats(), "odom_missing"), 1);
  EXPECT_EQ(Stat(slam.Stats(), "scans_skipped"), 1);
  ASSERT_EQ(slam.Trajectory().size(), 1u);
  EXPECT_EQ(slam.Trajectory().front().pose.x, 1.5);
}

}  // namespace
}  // namespace mwf::slam::graph
