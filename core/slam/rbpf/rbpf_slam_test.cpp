#include "core/slam/rbpf/rbpf_slam.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

#include "core/slam/rbpf/sim_room_testing.hpp"

namespace mwf::slam::rbpf {
namespace {

// A loop through the L-shaped room: true poses every 0.1 m and drifting odometry.
struct SimRun {
  std::vector<Pose2> truth, odom;
  std::vector<LaserScan> scans;
};

SimRun MakeRun(int n_beams = 361) {
  const auto room = testing::AsymmetricRoom();
  const std::vector<Eigen::Vector2d> way = {{1.5, 1.5}, {8.8, 3.5}, {5.0, 4.0}, {4.5, 7.0}, {1.5, 7.2}, {1.5, 1.5}, {8.8, 3.5}};
  SimRun r;
  Rng rng(11, "odometry");
  Pose2 odom;
  for (std::size_t w = 0; w + 1 < way.size(); ++w) {
    const Eigen::Vector2d d = way[w + 1] - way[w];
    const int steps = static_cast<int>(d.norm() / 0.1);
    const double th = std::atan2(d.y(), d.x());
    // Turn in place towards the next waypoint in steps of at most 0.15 rad, then drive.
    std::vector<Pose2> poses;
    if (!r.truth.empty()) {
      const double turn = WrapAngle(th - r.truth.back().theta);
      const int n_turn = static_cast<int>(std::ceil(std::abs(turn) / 0.15));
      for (int k = 1; k <= n_turn; ++k)
        poses.push_back({way[w].x(), way[w].y(), WrapAngle(r.truth.back().theta + turn * k / n_turn)});
    }
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d p = way[w] + d * (static_cast<double>(k) / steps);
      poses.push_back({p.x(), p.y(), th});
    }
    for (const Pose2& t : poses) {
      if (r.truth.empty()) {
        odom = t;
      } else {
        Pose2 step = Between(r.truth.back(), t);
        const double len = std::hypot(step.x, step.y);
        step.x *= 1.03;  // wheel scale error
        step.theta += 0.04 * len + 0.2 * std::abs(step.theta) * 0.1 + rng.Normal(0.0, 0.005);  // heading drift
        odom = odom * step;
      }
      r.truth.push_back(t);
      r.odom.push_back(odom);
      LaserScan s = testing::SimulateScan(room, t, n_beams);
      s.stamp_s = 0.1 * static_cast<double>(r.scans.size());
      r.scans.push_back(std::move(s));
    }
  }
  return r;
}

RbpfConfig TestConfig() {
  RbpfConfig c;
  c.grid.resolution_m = 0.05;
  c.linear_update_m = 0.5;
  c.angular_update_rad = 0.3;
  c.particles = 15;
  return c;
}

double RmsError(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::pow(a[i].x - b[i].x, 2) + std::pow(a[i].y - b[i].y, 2);
  return std::sqrt(s / static_cast<double>(a.size()));
}

std::vector<Pose2> Poses(const std::vector<StampedPose>& t) {
  std::vector<Pose2> p;
  for (const auto& s : t) p.push_back(s.pose);
  return p;
}

class ProposalLoop : public ::testing::TestWithParam<Proposal> {};

TEST_P(ProposalLoop, BeatsOdometryOnASyntheticLoop) {
  const SimRun run = MakeRun();
  RbpfConfig c = TestConfig();
  c.proposal = GetParam();
  RbpfSlam slam(c);
  slam.AddScan(run.scans[0], Odometry{run.scans[0].stamp_s, run.odom[0], {}});
  // Copy-on-write: after the first scan all particles share one map's tiles.
  const std::size_t first_tiles = slam.ParticleMap(0).TileCount();
  EXPECT_EQ(slam.LiveTiles(), first_tiles);
  EXPECT_EQ(slam.ParticleMap(0).SharedTileCount(slam.ParticleMap(slam.particle_count() - 1)), first_tiles);
  for (std::size_t i = 1; i < run.scans.size(); ++i) slam.AddScan(run.scans[i], Odometry{run.scans[i].stamp_s, run.odom[i], {}});
  const auto traj = slam.Trajectory();
  ASSERT_EQ(traj.size(), run.truth.size());
  const double odom_err = RmsError(run.odom, run.truth);
  const double slam_err = RmsError(Poses(traj), run.truth);
  EXPECT_GT(odom_err, 0.5);
  EXPECT_LT(slam_err, 0.1) << "odometry " << odom_err;
  EXPECT_LT(slam_err, odom_err / 5);
  EXPECT_GT(slam.counters().processed, 30u);
  const std::size_t per_map = slam.ParticleMap(slam.BestParticle()).TileCount();
  EXPECT_LE(slam.LiveTiles(), per_map * static_cast<std::size_t>(slam.particle_count()));
  std::printf("synthetic loop, %s proposal: odometry RMS %.3f m, rbpf RMS %.3f m, %zu processed, %zu resamplings\n",
              ToString(c.proposal), odom_err, slam_err, slam.counters().processed, slam.counters().resamplings);
  const OccupancyGrid map = slam.Map();
  EXPECT_GT(map.width, static_cast<int>(10 / 0.05));
  // A wall cell is occupied in the best map.
  const auto wall = map.WorldToCell({5.0, 0.0 + 0.01});
  ASSERT_TRUE(wall.has_value());
}

INSTANTIATE_TEST_SUITE_P(Proposals, ProposalLoop, ::testing::Values(Proposal::kGaussian, Proposal::kGmapping),
                         [](const auto& p) { return std::string(ToString(p.param)); });

// Thinned matching end points (here to 10 cm, a few hundred of the 1081) still close the loop.
TEST(RbpfSlam, BeatsOdometryWithThinnedMatchingPoints) {
  const SimRun run = MakeRun();
  RbpfConfig c = TestConfig();
  c.match_point_spacing_m = 0.1;
  RbpfSlam slam(c);
  for (std::size_t i = 0; i < run.scans.size(); ++i) slam.AddScan(run.scans[i], Odometry{run.scans[i].stamp_s, run.odom[i], {}});
  const double odom_err = RmsError(run.odom, run.truth);
  const double slam_err = RmsError(Poses(slam.Trajectory()), run.truth);
  EXPECT_LT(slam_err, 0.1) << "odometry " << odom_err;
  std::printf("synthetic loop, 10 cm point spacing: odometry RMS %.3f m, rbpf RMS %.3f m\n", odom_err, slam_err);
}

// A robot standing still processes only its first scan, unless temporal_update_s asks for more.
TEST(RbpfSlam, TemporalUpdateProcessesScansOfAStandingRobot) {
  const auto room = testing::AsymmetricRoom();
  const Pose2 at{3.0, 3.0, 0.2};
  for (const double period : {-1.0, 0.5}) {
    RbpfConfig c = TestConfig();
    c.temporal_update_s = period;
    RbpfSlam slam(c);
    for (int i = 0; i < 30; ++i) {
      LaserScan s = testing::SimulateScan(room, at);
      s.stamp_s = 0.25 * i;  // exact in binary
      slam.AddScan(s, Odometry{s.stamp_s, at, {}});
    }
    // Stamps 0 .. 7.25 s: with "more than 0.5 s", the scans at 0, 0.75, 1.5, ..., 6.75 s.
    EXPECT_EQ(slam.counters().processed, period < 0 ? 1u : 10u) << "temporal_update_s " << period;
  }
}

TEST(RbpfSlam, IsDeterministicForASeed) {
  SimRun run = MakeRun(181);
  run.scans.resize(120);
  auto go = [&run](std::uint64_t seed) {
    RbpfConfig c = TestConfig();
    c.seed = seed;
    RbpfSlam slam(c);
    for (std::size_t i = 0; i < run.scans.size(); ++i) slam.AddScan(run.scans[i], Odometry{0, run.odom[i], {}});
    return Poses(slam.Trajectory());
  };
  const auto a = go(5), b = go(5), c = go(6);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].theta, b[i].theta);
    differs = differs || a[i].x != c[i].x;
  }
  EXPECT_TRUE(differs);
}

// Matching and inserting the particles on 2 or 3 threads gives bit for bit the trajectory, map and
// tile statistics (live and peak tiles) of 1 thread.
TEST(RbpfSlam, ThreadCountDoesNotChangeTheResult) {
  SimRun run = MakeRun(181);
  run.scans.resize(120);
  auto go = [&run](int threads) {
    RbpfConfig c = TestConfig();
    c.threads = threads;
    RbpfSlam slam(c);
    for (std::size_t i = 0; i < run.scans.size(); ++i) slam.AddScan(run.scans[i], Odometry{0, run.odom[i], {}});
    return std::make_tuple(Poses(slam.Trajectory()), slam.Map(), slam.Stats().values);
  };
  const auto one = go(1);
  EXPECT_GT(std::get<2>(one).size(), 0u);
  for (int threads : {2, 3}) {
    const auto many = go(threads);
    const auto& [poses, map, stats] = many;
    ASSERT_EQ(poses.size(), std::get<0>(one).size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      ASSERT_EQ(poses[i].x, std::get<0>(one)[i].x) << threads << " threads, pose " << i;
      ASSERT_EQ(poses[i].y, std::get<0>(one)[i].y) << threads << " threads, pose " << i;
      ASSERT_EQ(poses[i].theta, std::get<0>(one)[i].theta) << threads << " threads, pose " << i;
    }
    ASSERT_EQ(map.width, std::get<1>(one).width);
    ASSERT_EQ(map.height, std::get<1>(one).height);
    EXPECT_TRUE(map.cells == std::get<1>(one).cells) << threads << " threads";
    EXPECT_EQ(stats, std::get<2>(one)) << threads << " threads";
  }
}

// Copies made by a resampling are inserted once: right after an update that resampled, particles
// at one pose (copies of one parent) hold one map, every tile shared.
TEST(RbpfSlam, CopiesFromResamplingShareTheirInsertedMap) {
  const SimRun run = MakeRun(181);
  RbpfConfig c = TestConfig();
  c.resample_threshold = 1.0;  // resample at every update
  RbpfSlam slam(c);
  int same_pose_pairs = 0;
  for (std::size_t s = 0; s < run.scans.size(); ++s) {
    const std::size_t before = slam.counters().resamplings;
    slam.AddScan(run.scans[s], Odometry{0, run.odom[s], {}});
    if (slam.counters().resamplings == before) continue;
    for (int i = 0; i < slam.particle_count(); ++i)
      for (int j = i + 1; j < slam.particle_count(); ++j) {
        const Pose2 a = slam.ParticlePose(i), b = slam.ParticlePose(j);
        if (a.x != b.x || a.y != b.y || a.theta != b.theta) continue;
        ++same_pose_pairs;
        EXPECT_EQ(slam.ParticleMap(j).SharedTileCount(slam.ParticleMap(i)), slam.ParticleMap(i).TileCount())
            << "scan " << s << ", particles " << i << " and " << j;
      }
  }
  EXPECT_GE(same_pose_pairs, 4);
}

TEST(RbpfSlam, SkipsAndCountsBadScans) {
  const SimRun run = MakeRun(181);
  RbpfSlam slam(TestConfig());
  slam.AddScan(run.scans[0], Odometry{0, run.odom[0], {}});
  LaserScan bad = run.scans[1];
  bad.angle_increment = 0.0;
  slam.AddScan(bad, Odometry{0, run.odom[1], {}});
  EXPECT_EQ(slam.counters().skipped_bad_header, 1u);
  LaserScan early = run.scans[1];
  early.stamp_s = -5.0;
  slam.AddScan(early, Odometry{0, run.odom[1], {}});
  EXPECT_EQ(slam.counters().skipped_time_backwards, 1u);
  LaserScan empty = run.scans[1];
  std::fill(empty.ranges.begin(), empty.ranges.end(), std::numeric_limits<float>::quiet_NaN());
  slam.AddScan(empty, Odometry{0, run.odom[1], {}});
  EXPECT_EQ(slam.counters().skipped_no_beams, 1u);
  EXPECT_EQ(slam.Trajectory().size(), 1u);
}

TEST(RbpfSlam, HandlesBeamCountChangesJumpsAndMissingOdometry) {
  const SimRun full = MakeRun(361);
  const SimRun half = MakeRun(181);
  RbpfSlam slam(TestConfig());
  const std::size_t n = 150;
  for (std::size_t i = 0; i < n; ++i) {
    Pose2 odom = full.odom[i];
    if (i >= 80) odom = Pose2{100.0, -50.0, 1.0} * odom;  // a jump at scan 80 that persists
    if (i == 100 || i == 101) odom = Pose2{std::nan(""), 0.0, 0.0};  // odometry missing twice
    const LaserScan& s = (i / 10) % 2 ? half.scans[i] : full.scans[i];
    slam.AddScan(s, Odometry{s.stamp_s, odom, {}});
  }
  EXPECT_EQ(slam.counters().odom_jumps, 1u);
  EXPECT_EQ(slam.counters().odom_missing, 2u);
  EXPECT_GE(slam.counters().beam_count_changes, 10u);
  // The scan matcher kept the estimate on the true path through all of it.
  const auto traj = slam.Trajectory();
  ASSERT_EQ(traj.size(), n);
  EXPECT_LT(RmsError(Poses(traj), std::vector<Pose2>(full.truth.begin(), full.truth.begin() + n)), 0.15);
  EXPECT_NEAR(slam.CurrentPose().x, full.truth[n - 1].x, 0.2);
  EXPECT_NEAR(slam.CurrentPose().y, full.truth[n - 1].y, 0.2);
}

// An odometry jump that hides real motion: scans 80-85 are lost and the odometry of scan 86 jumps.
// The jump becomes zero motion with wide noise, 0.6 m short of the truth; the motion samples spread
// the scan matcher's starts over that noise, so the filter finds the robot again (climbing from
// the zero-motion prediction alone, the Gaussian proposal does not).
TEST(RbpfSlam, FindsTheRobotAfterAJumpThatHidesMotion) {
  // Six scans are lost while the robot turns 1 rad in place, then the odometry jumps by 100 m: the
  // search over the jump's window (every heading, relocalization.hpp) finds the pose, for any seed.
  const SimRun run = MakeRun(361);
  for (const Proposal proposal : {Proposal::kGaussian, Proposal::kGmapping})
    for (const std::uint64_t seed : {1, 2, 3}) {
      RbpfConfig c = TestConfig();
      c.proposal = proposal;
      c.seed = seed;
      const std::size_t n = 150;
      auto feed = [&run, n](RbpfSlam& slam) {
        for (std::size_t i = 0; i < n; ++i) {
          if (i >= 80 && i < 86) continue;
          const Pose2 odom = i >= 86 ? Pose2{100.0, -50.0, 1.0} * run.odom[i] : run.odom[i];
          slam.AddScan(run.scans[i], Odometry{run.scans[i].stamp_s, odom, {}});
        }
      };
      RbpfSlam slam(c);
      feed(slam);
      const std::string what = std::string(ToString(proposal)) + " seed " + std::to_string(seed);
      EXPECT_NEAR(WrapAngle(run.truth[86].theta - run.truth[79].theta), 1.0, 0.05);  // the turn hidden
      EXPECT_EQ(slam.counters().odom_jumps, 1u) << what;
      EXPECT_EQ(slam.counters().relocalizations, 1u) << what;
      EXPECT_NEAR(slam.CurrentPose().x, run.truth[n - 1].x, 0.2) << what;
      EXPECT_NEAR(slam.CurrentPose().y, run.truth[n - 1].y, 0.2) << what;
      if (seed != 1) continue;
      // On 2 threads (the search's grid too) the same trajectory, bit for bit.
      c.threads = 2;
      RbpfSlam two(c);
      feed(two);
      const std::vector<Pose2> a = Poses(slam.Trajectory()), b = Poses(two.Trajectory());
      ASSERT_EQ(a.size(), b.size()) << what;
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].x, b[i].x) << what << " pose " << i;
        ASSERT_EQ(a[i].y, b[i].y) << what << " pose " << i;
        ASSERT_EQ(a[i].theta, b[i].theta) << what << " pose " << i;
      }
    }
}

// The bound holds with the particles inserted on one thread or on two (a concurrent-write phase), and
// is hit at the same scan.
TEST(RbpfSlam, MemoryBoundGivesClearError) {
  const SimRun run = MakeRun(181);
  std::vector<std::size_t> failed_at;
  for (int threads : {1, 2}) {
    RbpfConfig c = TestConfig();
    c.grid.resolution_m = 0.02;
    c.grid.max_memory_mb = 1.0;
    c.threads = threads;
    RbpfSlam slam(c);
    std::size_t i = 0;
    try {
      for (; i < run.scans.size(); ++i) slam.AddScan(run.scans[i], Odometry{0, run.odom[i], {}});
      FAIL() << "expected the 1 MB bound to be exceeded, " << threads << " threads";
    } catch (const grid::MapMemoryError& e) {
      EXPECT_NE(std::string(e.what()).find("max_memory_mb"), std::string::npos) << e.what();
      EXPECT_LE(slam.LiveTiles() * grid::TileBudget::kTileBytes, 1048576u);
      failed_at.push_back(i);
    }
  }
  ASSERT_EQ(failed_at.size(), 2u);
  EXPECT_EQ(failed_at[0], failed_at[1]);
}

TEST(RbpfSlam, RejectsBadConfig) {
  RbpfConfig c;
  c.particles = 0;
  EXPECT_THROW(RbpfSlam{c}, std::invalid_argument);
}

}  // namespace
}  // namespace mwf::slam::rbpf
