// The same short recording written as a ROS bag and as a CARMEN log, read back by the two loaders
// (hw/recordings) and run through the one Runner (core/runner): the same scans and odometry, and so
// the same pipeline output (people, filtered beams, SLAM trajectory and map).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/perception/perception_config.hpp"
#include "core/runner/recording.hpp"
#include "core/runner/runner.hpp"
#include "core/slam/factory/slam_factory.hpp"
#include "hw/carmen/carmen_log.hpp"
#include "hw/recordings/bag_recording.hpp"
#include "hw/recordings/carmen_recording.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/rosbag/bag_writer.hpp"

namespace mwf::recordings {
namespace {

// Range along a beam from (x, 0) at `angle` to the corridor (walls y = ±1.2, end x = 9) and two legs
// (circles of radius 0.06) of a person walking ahead; float-exact so both formats store it exactly.
double Range(double x, double angle, double t) {
  const double c = std::cos(angle), s = std::sin(angle);
  double r = 30.0;
  if (s > 1e-9) r = std::min(r, 1.2 / s);
  if (s < -1e-9) r = std::min(r, -1.2 / s);
  if (c > 1e-9) r = std::min(r, (9.0 - x) / c);
  for (double leg_y : {-0.12, 0.12}) {
    const double px = 2.0 + 0.6 * t - x, py = leg_y + 0.0 * t;  // the person walks at 0.6 m/s
    const double b = px * c + py * s, d2 = px * px + py * py - b * b, rr = 0.06 * 0.06;
    if (b > 0.0 && d2 < rr) r = std::min(r, b - std::sqrt(rr - d2));
  }
  return static_cast<double>(static_cast<float>(r));
}

// 40 scans at 8 Hz (stamps exact in binary and in nanoseconds; angles and limits float-exact), the robot driving straight at
// 0.5 m/s with heading 0 (so a bag's quaternion holds it exactly).
struct Written {
  std::string bag, log;
};

Written Write(const std::string& dir) {
  std::filesystem::create_directories(dir);
  Written w{dir + "/rec.bag", dir + "/rec.log"};
  rosbag::BagWriter bag(w.bag);
  carmen::CarmenWriter log(w.log);
  for (int i = 0; i < 40; ++i) {
    const double t = 100.0 + 0.125 * i;  // 1/8 s: exact
    const double x = 0.0625 * i;         // 0.5 m/s
    LaserScan s;
    s.stamp_s = t;
    s.frame_id = "base_link";
    s.angle_increment = 1.0 / 128.0;  // float-exact, as a bag's float32 fields hold it
    s.angle_min = -270.0 / 128.0;     // centred: 541 beams
    s.angle_max = 270.0 / 128.0;
    s.range_min = 0.03125;
    s.range_max = 30.0;
    for (int k = 0; k <= 540; ++k) s.ranges.push_back(Range(x, s.angle_min + k * s.angle_increment, t - 100.0));
    const Odometry odom{t, Pose2{x, 0.0, 0.0}, {0.5, 0.0, 0.0}};
    ros_msgs::WriteOdometry(bag, "/odom", odom, "odom", "base_link");
    ros_msgs::WriteLaserScan(bag, "/scan", s);
    log.WriteOdometry(odom);
    log.WriteLaser(s, odom.pose, odom.pose);
  }
  bag.Close();
  log.Close();
  return w;
}

struct Output {
  std::vector<std::size_t> people;
  std::vector<std::uint64_t> removed;
  std::vector<slam::StampedPose> trajectory;
  OccupancyGrid map;
};

class Collect : public runner::Sink {
 public:
  explicit Collect(Output& o) : o_(o) {}
  void OnScan(const runner::ScanStep& step) override {
    o_.people.push_back(step.result.people.size());
    o_.removed.push_back(step.pipeline.stats().beams_removed);
  }

 private:
  Output& o_;
};

Output RunPipeline(const runner::Recording& rec) {
  pipeline::PipelineConfig pc;
  perception::ChooseLegModel(pc.perception, rec.info.angle_increment_rad);
  pc.laser_in_base = rec.info.laser_in_base;
  slam::SlamConfig sc;
  sc.backend = "rbpf";
  sc.rbpf.particles = 5;
  sc.rbpf.linear_update_m = 0.2;
  pipeline::Pipeline pipe(pc, perception::LegDetector(pc.perception), slam::MakeSlam(sc, pc.laser_in_base));
  runner::Runner runner(pipe);
  Output out;
  Collect collect(out);
  runner.AddSink(&collect);
  runner::RecordingSource source(rec);
  runner.Run(source);
  pipe.slam()->Finish();
  out.trajectory = pipe.slam()->Trajectory();
  out.map = pipe.slam()->Map();
  return out;
}

TEST(Recordings, ABagAndACarmenLogOfOneRecordingGiveTheSamePipelineOutput) {
  const Written w = Write(::testing::TempDir() + "/mwf_recordings_same");
  BagRecordingOptions o;
  o.scan_topic = "/scan";
  o.odom_topic = "/odom";
  const runner::Recording bag = LoadBagRecording(w.bag, o).recording;
  const runner::Recording log = LoadCarmenRecording(w.log);
  ASSERT_EQ(bag.scans.size(), 40u);
  ASSERT_EQ(log.scans.size(), 40u);
  for (std::size_t i = 0; i < bag.scans.size(); ++i) {
    ASSERT_EQ(bag.scans[i].stamp_s, log.scans[i].stamp_s) << i;
    ASSERT_EQ(bag.scans[i].ranges, log.scans[i].ranges) << i;
    ASSERT_EQ(bag.scans[i].angle_min, log.scans[i].angle_min) << i;
    ASSERT_EQ(bag.scans[i].angle_increment, log.scans[i].angle_increment) << i;
    // (range_min is not in the CARMEN format: the reader's 0.001 m; no beam here is that short)
    ASSERT_EQ(bag.scans[i].range_max, log.scans[i].range_max) << i;
    ASSERT_EQ(bag.odom_at_scan[i].pose.y, log.odom_at_scan[i].pose.y) << i;
    ASSERT_EQ(bag.odom_at_scan[i].pose.x, log.odom_at_scan[i].pose.x) << i;
    ASSERT_EQ(bag.odom_at_scan[i].pose.theta, log.odom_at_scan[i].pose.theta) << i;
  }
  const Output a = RunPipeline(bag), b = RunPipeline(log);
  EXPECT_EQ(a.people, b.people);
  EXPECT_EQ(a.removed, b.removed);
  EXPECT_GT(a.removed.back(), 0u) << "the person ahead is filtered out";
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  ASSERT_GT(a.trajectory.size(), 5u);
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].pose.x, b.trajectory[i].pose.x) << i;
    EXPECT_EQ(a.trajectory[i].pose.theta, b.trajectory[i].pose.theta) << i;
  }
  EXPECT_EQ(a.map.cells, b.map.cells);
}

TEST(Recordings, AMissingTopicNamesTheBagAndWhatItHas) {
  const Written w = Write(::testing::TempDir() + "/mwf_recordings_missing");
  BagRecordingOptions o;
  o.scan_topic = "/scan";
  o.odom_topic = "/wheel_odom";
  try {
    LoadBagRecording(w.bag, o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no topic '/wheel_odom' for the odometry (the bag has: /odom, /scan)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mwf::recordings
