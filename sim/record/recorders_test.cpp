#include "sim/record/recorders.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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
    BagRecorder bag(bag_path, config.laser.mount);
    CarmenRecorder carmen(carmen_path, carmen541_path, 2, config.laser.mount);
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
  const Pose2 laser_in_world = truth_odom[5].pose * config.laser.mount;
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
  // The laser pose is the odometry pose composed with the mount.
  const auto& last = full.lasers.back();
  EXPECT_NEAR(last.laser_pose.x - last.odom_pose.x, 0.20 * std::cos(last.odom_pose.theta), 1e-6);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mwf::sim
