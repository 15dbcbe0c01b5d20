// Unit tests of what a CARMEN log states about its laser (rules at the top of carmen_log.hpp): the
// unit of the field-of-view and resolution PARAMs (radians or degrees, else an error naming the
// line), the mounting pose from PARAMs or from the scans' laser-vs-odometry poses, and TRUEPOS lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/config/testing/error_of.hpp"
#include "hw/carmen/carmen_log.hpp"

namespace mwf::carmen {
namespace {

constexpr double kDeg = M_PI / 180.0;

// `n` beams of 1 m at stamp t, laser pose `laser`, odometry pose `odom`.
std::string Flaser(int n, double t, const std::string& laser = "0 0 0", const std::string& odom = "0 0 0") {
  std::string l = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) l += " 1";
  return l + " " + laser + " " + odom + " " + std::to_string(t) + " h " + std::to_string(t) + "\n";
}

// The CarmenError message of parsing `text` as u.log ("" when it parses).
std::string ErrorOf(const std::string& text) {
  return config::testing::ErrorOf<CarmenError>([&] { ParseCarmenLog(text, "u.log"); });
}

TEST(CarmenUnits, FovInRadiansOrDegrees) {
  const CarmenLog rad = ParseCarmenLog("PARAM laser_front_laser_fov 3.14159 h 0\n" + Flaser(181, 1.0), "r.log");
  EXPECT_NEAR(rad.lasers.at(0).scan.angle_min, -3.14159 / 2, 1e-12);
  EXPECT_NEAR(rad.lasers.at(0).scan.angle_increment, 3.14159 / 180, 1e-12);
  EXPECT_EQ(rad.fov_note, "laser_front_laser_fov 3.14159 read as radians (180°)");
  const CarmenLog deg = ParseCarmenLog("PARAM laser_front_laser_fov 180 h 0\n" + Flaser(181, 1.0), "d.log");
  EXPECT_DOUBLE_EQ(deg.lasers.at(0).scan.angle_min, -90 * kDeg);
  EXPECT_EQ(deg.fov_note, "laser_front_laser_fov 180 read as degrees (180°)");
  const CarmenLog full = ParseCarmenLog("PARAM laser_front_laser_fov 6.2832 h 0\n" + Flaser(360, 1.0), "f.log");
  EXPECT_NEAR(full.lasers.at(0).scan.angle_min, -M_PI, 1e-4);  // 360° as radians
  const CarmenLog none = ParseCarmenLog(Flaser(180, 1.0), "n.log");
  EXPECT_EQ(none.fov_note, "no laser_front_laser_fov PARAM: 180° by the beam count (180 beams)");
}

TEST(CarmenUnits, ResolutionReadByTheSpanOfTheBeams) {
  // 0.5 over 360 beams spans 180: degrees; 0.00872665 spans 3.14: radians.
  const CarmenLog deg = ParseCarmenLog("PARAM laser_front_laser_resolution 0.5 h 0\n" + Flaser(360, 1.0), "d.log");
  EXPECT_DOUBLE_EQ(deg.lasers.at(0).scan.angle_increment, 0.5 * kDeg);
  EXPECT_EQ(deg.fov_note, "no laser_front_laser_fov PARAM: 180° by the beam count (360 beams); "
                          "laser_front_laser_resolution 0.5 read as degrees (0.5°: 360 beams span 180°)");
  const CarmenLog rad =
      ParseCarmenLog("PARAM laser_front_laser_fov 3.14159 h 0\nPARAM laser_front_laser_resolution 0.00872665 h 0\n" +
                         Flaser(360, 1.0),
                     "r.log");
  EXPECT_DOUBLE_EQ(rad.lasers.at(0).scan.angle_increment, 0.00872665);
  EXPECT_NE(rad.fov_note.find("laser_front_laser_resolution 0.00872665 read as radians (0.5°"), std::string::npos)
      << rad.fov_note;
}

TEST(CarmenUnits, AmbiguousOrImpossibleValuesNameTheLine) {
  // 6.5: more than 2 pi as radians, a 6.5° scanner as degrees.
  EXPECT_EQ(ErrorOf("# x\nPARAM laser_front_laser_fov 6.5 h 0\n" + Flaser(3, 1.0)),
            "u.log:2: PARAM laser_front_laser_fov '6.5' (read for the FLASER line 3): expected a field of view in "
            "radians (0 < v <= 2 pi) or degrees (7 < v <= 360), found above 2 pi as radians and below 7 as degrees "
            "(no scanner has that field of view)");
  EXPECT_NE(ErrorOf("PARAM laser_front_laser_fov 400 h 0\n" + Flaser(3, 1.0)).find("u.log:1:"), std::string::npos);
  EXPECT_NE(ErrorOf("PARAM laser_front_laser_fov wide h 0\n" + Flaser(3, 1.0)).find("found not a number"),
            std::string::npos);
  // 3 per beam over 180 beams spans 540: neither a radian nor a degree field of view.
  EXPECT_EQ(ErrorOf(Flaser(180, 1.0) + "PARAM laser_front_laser_resolution 3 h 0\n"),
            "u.log:2: PARAM laser_front_laser_resolution '3' (read for the FLASER line 1): its 180 beams would span "
            "540, above 360 degrees; expected a span in radians (<= 2 pi) or degrees (7 .. 360]");
  // 0.035 over 180 beams spans 6.3: above 2 pi as radians, a 6.3° scanner as degrees.
  EXPECT_NE(ErrorOf("PARAM laser_front_laser_resolution 0.035 h 0\n" + Flaser(180, 1.0)).find("below 7 as degrees"),
            std::string::npos);
}

TEST(CarmenMount, FromParams) {
  const CarmenLog log = ParseCarmenLog("PARAM robot_frontlaser_offset 0.2 h 0\n" + Flaser(3, 1.0, "0.2 0 0") +
                                           Flaser(3, 2.0, "1 1.2 1.5707963267948966", "1 1 1.5707963267948966"),
                                       "p.log");
  ASSERT_TRUE(log.laser_in_base.has_value());
  EXPECT_DOUBLE_EQ(log.laser_in_base->x, 0.2);
  EXPECT_DOUBLE_EQ(log.laser_in_base->y, 0.0);
  EXPECT_DOUBLE_EQ(log.laser_in_base->theta, 0.0);
  EXPECT_EQ(log.laser_in_base_source,
            "PARAM robot_frontlaser_offset 0.2; the FLASER laser pose vs odometry pose agrees (2 scans)");
  // All three PARAMs, and a scan placed by them (laser pose = the mount at the origin).
  const std::string params =
      "PARAM robot_frontlaser_offset -0.04 h 0\nPARAM robot_frontlaser_side_offset 0.1 h 0\n"
      "PARAM robot_frontlaser_angular_offset 0.05 h 0\n";
  const CarmenLog three = ParseCarmenLog(params + Flaser(3, 1.0, "-0.04 0.1 0.05", "0 0 0"), "t.log");
  ASSERT_TRUE(three.laser_in_base.has_value());
  EXPECT_DOUBLE_EQ(three.laser_in_base->x, -0.04);
  EXPECT_DOUBLE_EQ(three.laser_in_base->y, 0.1);
  EXPECT_DOUBLE_EQ(three.laser_in_base->theta, 0.05);
  EXPECT_EQ(three.laser_in_base_source,
            "PARAM robot_frontlaser_offset -0.04, robot_frontlaser_side_offset 0.1, robot_frontlaser_angular_offset "
            "0.05; the FLASER laser pose vs odometry pose agrees (1 scan)");
  // Scans whose laser and odometry poses are equal contradict the PARAMs: the scans win (exactly the
  // identity), and the source says so.
  const CarmenLog equal = ParseCarmenLog(params + Flaser(3, 1.0, "1 2 3", "1 2 3"), "e.log");
  ASSERT_TRUE(equal.laser_in_base.has_value());
  EXPECT_EQ(equal.laser_in_base->x, 0.0);
  EXPECT_EQ(equal.laser_in_base->y, 0.0);
  EXPECT_EQ(equal.laser_in_base->theta, 0.0);
  EXPECT_EQ(equal.laser_in_base_source,
            "FLASER laser pose vs odometry pose (0, 0, 0) (constant over 1 scan), used over PARAM "
            "robot_frontlaser_offset -0.04, robot_frontlaser_side_offset 0.1, robot_frontlaser_angular_offset 0.05, "
            "which differs");
  EXPECT_EQ(ErrorOf("PARAM robot_frontlaser_offset 20cm h 0\n" + Flaser(3, 1.0)),
            "u.log:1: PARAM robot_frontlaser_offset '20cm': expected a number (metres)");
}

// ROBOTLASER1 with the laser 0.3 m ahead and 0.1 rad turned, the robot at (x, y, th).
std::string RobotLaser(double x, double y, double th, double t, double ahead = 0.3, double turn = 0.1) {
  const Pose2 laser = Pose2{x, y, th} * Pose2{ahead, 0.0, turn};
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "ROBOTLASER1 0 -1.5 3.0 0.75 30 0.01 0 5 1 2 3 4 5 0 %.17g %.17g %.17g %.17g %.17g %.17g 0 0 0.1 0.2 "
                "0.3 %.17g h %.17g\n",
                laser.x, laser.y, laser.theta, x, y, th, t, t);
  return buf;
}

TEST(CarmenMount, FromTheScansWhenConstant) {
  const CarmenLog log =
      ParseCarmenLog(RobotLaser(0, 0, 0, 1) + RobotLaser(1, 2, 2.5, 2) + RobotLaser(-3, 1, -3.1, 3), "r.log");
  ASSERT_TRUE(log.laser_in_base.has_value());
  EXPECT_NEAR(log.laser_in_base->x, 0.3, 1e-12);
  EXPECT_NEAR(log.laser_in_base->y, 0.0, 1e-12);
  EXPECT_NEAR(log.laser_in_base->theta, 0.1, 1e-12);
  EXPECT_EQ(log.laser_in_base_source, "ROBOTLASER1 laser pose vs robot pose (constant over 3 scans)");
  EXPECT_EQ(log.fov_note, "ROBOTLASER1 lines state their start angle, fov and resolution (radians)");
  // Old logs: both FLASER triples equal, so no offset.
  const CarmenLog equal = ParseCarmenLog(Flaser(3, 1.0, "1 2 3", "1 2 3") + Flaser(3, 2.0, "4 5 6", "4 5 6"), "e.log");
  ASSERT_TRUE(equal.laser_in_base.has_value());
  EXPECT_EQ(equal.laser_in_base->x, 0.0);
  EXPECT_EQ(equal.laser_in_base_source, "FLASER laser pose vs odometry pose (constant over 2 scans)");
}

TEST(CarmenMount, UnsetWhenTheScansDisagreeOrCarryNoPose) {
  const CarmenLog varies = ParseCarmenLog(RobotLaser(0, 0, 0, 1) + RobotLaser(1, 2, 2.5, 2, 0.305, 0.1), "v.log");
  EXPECT_FALSE(varies.laser_in_base.has_value());
  EXPECT_EQ(varies.laser_in_base_source,
            "not stated: no PARAM robot_frontlaser_offset, and the ROBOTLASER1 laser pose vs robot pose varies by "
            "up to 0.005 m and 0 rad over 2 scans");
  const CarmenLog raw = ParseCarmenLog(
      "ODOM 0 0 0 0 0 0 10.0 h 10.0\nRAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 0 10.5 h 10.5\nODOM 1 0 0 0 0 0 11 h 11\n",
      "raw.log");
  EXPECT_FALSE(raw.laser_in_base.has_value());
  EXPECT_EQ(raw.laser_in_base_source, "not stated: no PARAM robot_frontlaser_offset and no scan with a laser pose");
}

TEST(CarmenTruePos, ReadWhenPresentAbsentOtherwise) {
  const std::string text = "TRUEPOS 1 2 0.5 1.1 2.1 0.6 158.4 sim 158.41\n" + Flaser(3, 158.4);
  const CarmenLog log = ParseCarmenLog(text, "t.log");
  ASSERT_EQ(log.true_poses.size(), 1u);
  EXPECT_EQ(log.unknown_lines, 0u);
  const TruePoseRecord& r = log.true_poses[0];
  EXPECT_EQ(r.line, 1u);
  EXPECT_DOUBLE_EQ(r.true_pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(r.odom_pose.y, 2.1);
  EXPECT_DOUBLE_EQ(r.stamp_s, 158.4);
  EXPECT_DOUBLE_EQ(r.logger_timestamp_s, 158.41);
  EXPECT_EQ(r.host, "sim");
  EXPECT_TRUE(ParseCarmenLog(Flaser(3, 1.0), "n.log").true_poses.empty());
  EXPECT_EQ(ErrorOf("TRUEPOS 1 2 3 4 5 6\n"),
            "u.log:1: TRUEPOS: expected TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta timestamp [host "
            "logger_timestamp] (8 tokens), found 7");
}

TEST(CarmenWriter, WritesTheMountAndTruePosesExactly) {
  const auto path = std::filesystem::temp_directory_path() / ("mwf_carmen_mount_" + std::to_string(::getpid()) + ".log");
  {
    CarmenWriter w(path.string());
    w.WriteLaserInBase({0.2, -1.0 / 3.0, 0.1});
    w.WriteTruePose(0.025, {1.0 / 7.0, 2, -3}, {4, 5, 6});
    w.Close();
  }
  const CarmenLog log = ReadCarmenLog(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(log.laser_in_base.has_value());
  EXPECT_EQ(log.laser_in_base->x, 0.2);
  EXPECT_EQ(log.laser_in_base->y, -1.0 / 3.0);
  EXPECT_EQ(log.laser_in_base->theta, 0.1);
  ASSERT_EQ(log.true_poses.size(), 1u);
  EXPECT_EQ(log.true_poses[0].true_pose.x, 1.0 / 7.0);
  EXPECT_EQ(log.true_poses[0].odom_pose.theta, 6.0);
  EXPECT_EQ(log.true_poses[0].stamp_s, 0.025);
}

}  // namespace
}  // namespace mwf::carmen
