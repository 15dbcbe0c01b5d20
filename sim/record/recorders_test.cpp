#include "sim/record/recorders.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/types/odometry_interpolation.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/topics.hpp"
#include "hw/rosbag/bag_reader.hpp"
#include "sim/engine/simulation.hpp"

namespace mwf::sim {
namespace {

world::Geometry Room() {
  world::Geometry g;
  g.walls.push_back({{{-2, -2}, {10, -2}, {10, 2}, {-2, 2}}, true, "outer"});
  return g;
}

agents::PersonSpec Walker() {
  agents::PersonSpec p;
  p.name = "walker";
  p.start = {3, -1.5, M_PI / 2};
  p.route = {{{3, 1.5}, 0.0, 0.0}};
  p.yield_distance_m = 0.0;
  return p;
}

TEST(Recorders, BagAndCarmenLogsReadBack) {
  const auto dir = std::filesystem::temp_directory_path() / "mwf_sim_record_test";
  std::filesystem::create_directories(dir);
  const std::string bag_path = (dir / "log.bag").string();
  const std::string carmen_path = (dir / "log.carmen").string();
  const std::string carmen541_path = (dir / "log_541.carmen").string();
  const SimConfig config;
  Simulation sim(Room(), {Walker()}, {0, 0, 0}, config, 1);
  {
    BagRecorder bag(bag_path, config.laser.laser_in_base);
    CarmenRecorder carmen(carmen_path, carmen541_path, 2, config.laser.laser_in_base);
    PathRecorder paths;
    sim.AddObserver(&bag);
    sim.AddObserver(&carmen);
    sim.AddObserver(&paths);
    while (sim.time_s() < 1.0) {
      sim.Command({0.3, 0, 0});
      sim.Step();
    }
    bag.Close();
    carmen.Close();
    EXPECT_EQ(paths.robot_path.size(), 40u);
    ASSERT_EQ(paths.people_paths.size(), 1u);
    EXPECT_EQ(paths.people_paths[0].size(), 40u);
  }
  const rosbag::BagReader reader(bag_path);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kScanTopic), 40u);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kOdomTopic), 50u);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kTfTopic), 90u);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kCmdVelTopic), 200u);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kTruthOdomTopic), 40u);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kTruthPeopleTopic), 40u);
  EXPECT_EQ(reader.MessageCount(ros_msgs::kTruthLegsTopic), 40u);
  const auto scans = ros_msgs::ReadLaserScans(reader, ros_msgs::kScanTopic);
  ASSERT_EQ(scans.size(), 40u);
  EXPECT_EQ(scans[0].ranges.size(), 1081u);
  EXPECT_NEAR(scans[39].stamp_s, 0.975, 1e-9);
  const auto legs = ros_msgs::ReadTopic<ros_msgs::PoseArray>(reader, ros_msgs::kTruthLegsTopic);
  EXPECT_EQ(legs[0].msg.poses.size(), 2u);
  // The same people in the scan's frame: world position = truth laser pose ∘ laser-frame position.
  const auto world = ros_msgs::ReadTopic<ros_msgs::PersonArray>(reader, ros_msgs::kTruthPeopleTopic);
  const auto in_laser = ros_msgs::ReadTopic<ros_msgs::PersonArray>(reader, ros_msgs::kTruthPeopleLaserTopic);
  const auto truth_odom = ros_msgs::ReadOdometry(reader, ros_msgs::kTruthOdomTopic);
  ASSERT_EQ(in_laser.size(), 40u);
  EXPECT_EQ(in_laser[0].msg.header.frame_id, scans[0].frame_id);
  const Pose2 laser_in_world = truth_odom[5].pose * config.laser.laser_in_base;
  const Pose2 back = laser_in_world * ros_msgs::Pose2FromPose(in_laser[5].msg.people[0].pose);
  EXPECT_NEAR(back.x, world[5].msg.people[0].pose.position.x, 1e-6);
  EXPECT_NEAR(back.y, world[5].msg.people[0].pose.position.y, 1e-6);

  const carmen::CarmenLog full = carmen::ReadCarmenLog(carmen_path);
  ASSERT_EQ(full.lasers.size(), 40u);
  EXPECT_EQ(full.odometry.size(), 50u);
  EXPECT_EQ(full.lasers[0].scan.ranges.size(), 1081u);
  const carmen::CarmenLog half = carmen::ReadCarmenLog(carmen541_path);
  ASSERT_EQ(half.lasers.size(), 40u);
  EXPECT_EQ(half.lasers[0].scan.ranges.size(), 541u);
  EXPECT_NEAR(half.lasers[0].scan.angle_increment, 0.5 * M_PI / 180, 1e-9);
  // The laser pose is the odometry pose composed with the mount, which the log states.
  const auto& last = full.lasers.back();
  EXPECT_NEAR(last.laser_pose.x - last.odom_pose.x, 0.20 * std::cos(last.odom_pose.theta), 1e-6);
  for (const carmen::CarmenLog* log : {&full, &half}) {
    ASSERT_TRUE(log->laser_in_base.has_value());
    EXPECT_EQ(log->laser_in_base->x, config.laser.laser_in_base.x);
    EXPECT_EQ(log->laser_in_base->y, config.laser.laser_in_base.y);
    EXPECT_EQ(log->laser_in_base->theta, config.laser.laser_in_base.theta);
    EXPECT_EQ(log->laser_in_base_source,
              "PARAM robot_frontlaser_offset 0.2, robot_frontlaser_side_offset 0, robot_frontlaser_angular_offset 0; "
              "the FLASER laser pose vs odometry pose agrees (40 scans)");
    ASSERT_EQ(log->true_poses.size(), 40u);
  }
  // Each scan's odometry is the 50 Hz odometry interpolated at the scan's stamp (40 Hz: scans fall
  // between odometry messages), not the latest message; TRUEPOS carries the true pose (as /truth/odom).
  std::vector<Odometry> odom;
  for (const auto& o : full.odometry) odom.push_back(o.odometry);
  std::size_t between = 0;
  for (std::size_t k = 0; k < full.lasers.size(); ++k) {
    const auto& l = full.lasers[k];
    const Odometry expect = InterpolateOdometry(odom, l.scan.stamp_s);
    EXPECT_NEAR(l.odom_pose.x, expect.pose.x, 1e-12) << k;
    EXPECT_NEAR(l.odom_pose.y, expect.pose.y, 1e-12) << k;
    EXPECT_NEAR(l.odom_pose.theta, expect.pose.theta, 1e-12) << k;
    between += std::abs(std::remainder(l.scan.stamp_s, 0.02)) > 1e-9;
    const auto& t = full.true_poses[k];
    EXPECT_EQ(t.stamp_s, l.scan.stamp_s);
    EXPECT_EQ(t.odom_pose.x, l.odom_pose.x);
    EXPECT_NEAR(t.true_pose.x, truth_odom[k].pose.x, 1e-12);
    EXPECT_NEAR(t.true_pose.theta, truth_odom[k].pose.theta, 1e-12);
  }
  EXPECT_EQ(between, 30u);  // 10 of the 40 scan stamps (0, 0.1, .. 0.9 s) coincide with an odometry message
  // File order stays time order: every line's stamp is at least the one before.
  std::ifstream in(carmen_path);
  double prev = -1.0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("FLASER", 0) != 0 && line.rfind("ODOM", 0) != 0 && line.rfind("TRUEPOS", 0) != 0) continue;
    const double t = std::stod(line.substr(line.rfind(' ') + 1));
    EXPECT_GE(t, prev) << line.substr(0, 40);
    prev = t;
  }
  std::filesystem::remove_all(dir);
}

// The CARMEN recorder alone, fed by hand: odometry at 0 and 0.02 s moving along x at 1 m/s, scans at
// 0.01 s (written when the 0.02 s odometry arrives: interpolated, 0.01 m) and 0.03 s (still waiting
// at Close(): extrapolated with the last twist, 0.03 m). The mount goes to the PARAM lines.
TEST(Recorders, CarmenOdometryAtTheScanStamp) {
  const auto path = std::filesystem::temp_directory_path() / ("mwf_sim_carmen_" + std::to_string(::getpid()) + ".log");
  const Pose2 mount{0.2, 0.05, 0.1};
  {
    CarmenRecorder carmen(path.string(), "", 1, mount);
    ScanFrame f;
    f.scan.angle_min = -0.5;
    f.scan.angle_increment = 0.5;
    f.scan.angle_max = 0.5;
    f.scan.range_max = 10.0;
    f.scan.ranges = {1.0f, 2.0f, 3.0f};
    carmen.OnOdometry(Odometry{0.0, {0, 0, 0}, {1.0, 0, 0}});
    f.scan.stamp_s = 0.01;
    f.truth.robot_pose = {5, 6, 0.5};
    carmen.OnScan(f);
    carmen.OnOdometry(Odometry{0.02, {0.02, 0, 0}, {1.0, 0, 0}});
    f.scan.stamp_s = 0.03;
    carmen.OnScan(f);
    carmen.Close();
  }
  const carmen::CarmenLog log = carmen::ReadCarmenLog(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(log.lasers.size(), 2u);
  EXPECT_NEAR(log.lasers[0].odom_pose.x, 0.01, 1e-12);
  EXPECT_NEAR(log.lasers[1].odom_pose.x, 0.03, 1e-12);
  const Pose2 laser = Pose2{0.01, 0, 0} * mount;
  EXPECT_NEAR(log.lasers[0].laser_pose.y, laser.y, 1e-12);
  ASSERT_EQ(log.true_poses.size(), 2u);
  EXPECT_EQ(log.true_poses[0].true_pose.x, 5.0);
  EXPECT_EQ(log.true_poses[1].stamp_s, 0.03);
  ASSERT_TRUE(log.laser_in_base.has_value());
  EXPECT_EQ(log.laser_in_base->y, 0.05);
  EXPECT_EQ(log.laser_in_base->theta, 0.1);
}

}  // namespace
}  // namespace mwf::sim
