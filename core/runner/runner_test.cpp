// The Runner (core/runner/runner.hpp) over a recording: every scan reaches the pipeline once, in
// order, with the odometry the recording states, and each step reaches the sinks.
#include "core/runner/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/runner/recording.hpp"

namespace mwf::runner {
namespace {

LaserScan Scan(double t) {
  LaserScan s;
  s.stamp_s = t;
  s.angle_min = -1.0;
  s.angle_increment = 0.5;
  s.range_min = 0.1;
  s.range_max = 10.0;
  s.ranges = {2.0, 2.0, 2.0, 2.0, 2.0};
  return s;
}

class CountingSink : public Sink {
 public:
  void OnScan(const ScanStep& step) override {
    stamps.push_back(step.scan.stamp_s);
    used.push_back(step.result.used);
    x.push_back(step.result.odom.pose.x);
  }
  std::vector<double> stamps, x;
  std::vector<bool> used;
};

TEST(Runner, RecordingScansReachTheSinksInOrderWithTheirStatedOdometry) {
  Recording rec;
  rec.info.kind = "test";
  for (int i = 0; i < 4; ++i) {
    rec.scans.push_back(Scan(0.1 * (i + 1)));
    rec.odom_at_scan.push_back(Odometry{0.1 * (i + 1), Pose2{0.5 * i, 0.0, 0.0}, {}});
  }
  rec.odom_at_scan[2].pose.x = std::numeric_limits<double>::quiet_NaN();  // missing
  pipeline::PipelineConfig pc;
  pc.track_people = false;
  pipeline::Pipeline pipe(pc, nullptr);
  Runner runner(pipe);
  CountingSink sink;
  runner.AddSink(&sink);
  RecordingSource source(rec);
  runner.Run(source);
  ASSERT_EQ(sink.stamps.size(), 4u);
  EXPECT_DOUBLE_EQ(sink.stamps[3], 0.4);
  EXPECT_EQ(sink.x[1], 0.5);  // as stated, not interpolated
  EXPECT_EQ(pipe.stats().scans, 4u);
}

TEST(Runner, FollowingNeedsASourceThatTakesCommands) {
  Recording rec;
  rec.info.kind = "rosbag";
  rec.info.name = "x.bag";
  pipeline::PipelineConfig pc;
  pc.track_people = false;
  pipeline::Pipeline pipe(pc, nullptr);
  Runner runner(pipe, follow::FollowerConfig{});
  RecordingSource source(rec);
  EXPECT_THROW(runner.Run(source), std::invalid_argument);
}

TEST(Runner, APipelineThatTracksPeopleNeedsADetector) {
  pipeline::PipelineConfig pc;
  EXPECT_THROW(pipeline::Pipeline(pc, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace mwf::runner
