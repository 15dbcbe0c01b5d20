#include "bench/run/timed_slam.hpp"

#include <gtest/gtest.h>

#include "core/slam/rbpf/rbpf_slam.hpp"
#include "core/slam/rbpf/sim_room_testing.hpp"

namespace mwf::run {
namespace {

// With a clock that advances 1 s per reading, every AddScan takes 1 s; only the scans on which the
// rbpf filter ran count as processed updates, and the result is the back end's.
TEST(TimedSlam, TimesTheProcessedUpdatesOfTheBackEnd) {
  slam::rbpf::RbpfConfig c;
  c.particles = 3;
  c.grid.resolution_m = 0.05;
  c.linear_update_m = 0.3;
  auto backend = std::make_unique<slam::rbpf::RbpfSlam>(c);
  const slam::rbpf::RbpfSlam* rbpf = backend.get();
  double now = 0.0;
  TimedSlam timed(std::move(backend), [&now] { return now += 1.0; });
  const auto room = slam::rbpf::testing::AsymmetricRoom();
  for (int i = 0; i < 20; ++i) {
    const Pose2 p{1.5 + 0.1 * i, 1.5, 0.2};
    LaserScan s = slam::rbpf::testing::SimulateScan(room, p);
    s.stamp_s = 0.1 * i;
    timed.AddScan(s, Odometry{s.stamp_s, p, {}});
  }
  const SlamTiming& t = timed.timing();
  EXPECT_EQ(t.scans, 20u);
  EXPECT_DOUBLE_EQ(t.total_s, 20.0);
  EXPECT_EQ(t.processed_updates, static_cast<std::size_t>(rbpf->counters().processed));
  EXPECT_GT(t.processed_updates, 3u);
  EXPECT_LT(t.processed_updates, 20u);
  EXPECT_DOUBLE_EQ(t.MeanProcessedMs(), 1000.0);
  EXPECT_EQ(timed.Trajectory().size(), rbpf->Trajectory().size());
  EXPECT_EQ(timed.Name(), rbpf->Name());
}

}  // namespace
}  // namespace mwf::run
