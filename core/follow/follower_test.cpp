#include "core/follow/follower.hpp"

#include <gtest/gtest.h>

#include "core/config/testing/round_trip.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/follow/follower_config.hpp"
#include "core/follow/test_scans.hpp"

namespace mwf::follow {
namespace {

using test_scans::OpenScan;

PersonTrack P(std::uint32_t id, double x, double y) {
  PersonTrack p;
  p.id = id;
  p.position = {x, y};
  return p;
}

// Closed loop on a kinematic unicycle: the robot converges to the follow distance behind a
// person walking straight at 0.8 m/s.
TEST(Follower, KeepsSetDistanceBehindWalkingPerson) {
  Follower f;
  const LaserScan scan = OpenScan();
  Pose2 robot;
  double px = 3.0;
  const double dt = 0.025;
  double dist_sum = 0;
  int n = 0;
  for (int k = 0; k < 1600; ++k) {  // 40 s
    const double t = k * dt;
    px += 0.8 * dt;
    FollowerInput in;
    in.now_s = t;
    in.last_scan_stamp_s = t;
    in.last_odom_stamp_s = t;
    in.robot_in_odom = robot;
    in.people = {P(1, px, 0.5)};
    in.people[0].velocity = {0.8, 0.0};
    in.raw_scan = &scan;
    const FollowerOutput out = f.Update(in);
    EXPECT_LE(out.command.vx, 1.3);
    EXPECT_GE(out.command.vx, 0.0);
    robot = robot * Pose2{out.command.vx * dt, 0.0, out.command.wz * dt};
    if (t > 20.0) {
      dist_sum += out.target_distance_m;
      ++n;
    }
  }
  EXPECT_NEAR(dist_sum / n, 1.0, 0.1);
  EXPECT_NEAR(robot.y, 0.5, 0.1);
}

TEST(Follower, StaleInputsStopAtOnce) {
  Follower f;
  const LaserScan scan = OpenScan();
  FollowerInput in;
  in.now_s = 1.0;
  in.last_scan_stamp_s = 1.0;
  in.last_odom_stamp_s = 1.0;
  in.people = {P(1, 3.0, 0.0)};
  in.raw_scan = &scan;
  for (int i = 0; i < 40; ++i) {
    in.now_s += 0.025;
    in.last_scan_stamp_s = in.now_s;
    in.last_odom_stamp_s = in.now_s;
    f.Update(in);
  }
  in.now_s += 0.3;  // scans stopped 0.3 s ago
  in.last_odom_stamp_s = in.now_s;
  const FollowerOutput out = f.Update(in);
  EXPECT_EQ(out.state, FollowState::kStale);
  EXPECT_EQ(out.command.vx, 0.0);
  EXPECT_EQ(out.command.wz, 0.0);
  EXPECT_FALSE(out.event.empty());
}

TEST(Follower, NoPersonMeansNoMotion) {
  Follower f;
  const LaserScan scan = OpenScan();
  FollowerInput in;
  in.last_scan_stamp_s = 0.0;
  in.last_odom_stamp_s = 0.0;
  in.raw_scan = &scan;
  const FollowerOutput out = f.Update(in);
  EXPECT_EQ(out.state, FollowState::kWaitingForTarget);
  EXPECT_EQ(out.command.vx, 0.0);
}

TEST(FollowerConfig, LoadsAndValidates) {
  const auto d = config::LoadString("follow_distance: 1.5\nlinear_pid: {kp: 0.5}\ntarget: {selection: closest}\n", "f.yaml");
  config::MapReader r(d.root, d.file);
  FollowerConfig c;
  LoadFollowerConfig(r, c);
  EXPECT_EQ(c.follow_distance_m, 1.5);
  EXPECT_EQ(c.linear.kp, 0.5);
  EXPECT_EQ(c.target.mode, SelectionMode::kClosest);
  EXPECT_TRUE(c.target.start_standing);
  const auto off = config::LoadString("target: {start_standing: false}\n", "o.yaml");
  config::MapReader ro(off.root, off.file);
  FollowerConfig co;
  LoadFollowerConfig(ro, co);
  EXPECT_FALSE(co.target.start_standing);
  const auto bad = config::LoadString("target: {selection: nearest}\n", "b.yaml");
  config::MapReader rb(bad.root, bad.file);
  FollowerConfig cb;
  try {
    LoadFollowerConfig(rb, cb);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("b.yaml:1:21: key 'target.selection': expected one of"), std::string::npos)
        << e.what();
  }
}

// ToYaml writes every key the loader reads (and no other: the loader rejects unknown keys).
TEST(Follower, ConfigWritesTheKeysItReads) {
  FollowerConfig changed;
  changed.follow_distance_m = 1.2;
  changed.velocity_feedforward = 0.5;
  changed.linear.kp = 0.7;
  changed.linear.output_max = 1.1;
  changed.angular.output_max = 3.0;
  changed.angular.output_min = -3.0;
  changed.target.mode = SelectionMode::kGivenPosition;
  changed.target.given_position = {2.5, -1.0 / 3.0};
  changed.target.start_standing = false;
  changed.target.reacquire_timeout_s = 6.0;
  changed.safety.slow_distance_m = 1.5;
  for (const FollowerConfig& c : {FollowerConfig{}, changed}) {
    const YAML::Node n = ToYaml(c);
    const FollowerConfig back = config::testing::ReloadAsText(n, [](config::MapReader& r) {
      FollowerConfig b;
      LoadFollowerConfig(r, b);
      return b;
    });
    EXPECT_TRUE(back == c) << YAML::Dump(n);
  }
}

}  // namespace
}  // namespace mwf::follow
