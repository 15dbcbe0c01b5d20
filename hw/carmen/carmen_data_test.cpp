// Data tests: the Radish CARMEN logs in ../shared/data/carmen (skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "hw/carmen/carmen_log.hpp"

namespace mwf::carmen {
namespace {

namespace fs = std::filesystem;

struct Expect {
  const char* file;
  std::size_t scans;
  std::size_t beams;
  std::size_t backward_stamps;  // FLASER stamps earlier than the one before (intel has four)
  std::size_t no_returns;       // readings beyond range_max (80 m default; aces: its saturation value 50 m)
};

class RealCarmenLog : public ::testing::TestWithParam<Expect> {};

TEST_P(RealCarmenLog, CountsGeometryAndOrder) {
  const Expect e = GetParam();
  const std::string path = std::string(MWF_SHARED_DIR "/data/carmen/") + e.file;
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/data absent: " << path << " not found";
  const CarmenLog log = ReadCarmenLog(path);
  ASSERT_EQ(log.lasers.size(), e.scans);
  EXPECT_EQ(log.neff_lines, e.scans);
  EXPECT_EQ(log.bad_lines, 0u);
  EXPECT_GT(log.odometry.size(), 10 * e.scans);
  double prev = -1.0;
  std::size_t valid = 0, total = 0, backward = 0;
  for (const LaserRecord& l : log.lasers) {
    ASSERT_EQ(l.scan.ranges.size(), e.beams);
    EXPECT_DOUBLE_EQ(l.scan.angle_min, -M_PI / 2);
    EXPECT_DOUBLE_EQ(l.scan.angle_increment, M_PI / static_cast<double>(e.beams));
    backward += l.scan.stamp_s < prev ? 1 : 0;
    prev = l.scan.stamp_s;
    for (std::size_t i = 0; i < l.scan.size(); ++i) valid += l.scan.IsValid(i) ? 1 : 0;
    total += l.scan.size();
  }
  EXPECT_EQ(backward, e.backward_stamps);
  EXPECT_EQ(total - valid, e.no_returns);
}

INSTANTIATE_TEST_SUITE_P(Radish, RealCarmenLog,
                         ::testing::Values(Expect{"intel-corrected.log.gz", 910, 180, 4, 4172},
                                           Expect{"aces-corrected.log.gz", 440, 180, 0, 620},
                                           Expect{"freiburg-101-corrected.log.gz", 292, 360, 0, 12555}),
                         [](const auto& p) {
                           const std::string f = p.param.file;
                           return f.substr(0, f.find('-'));
                         });

// aces has no range PARAM and saturates at exactly 50 m: the reader detects it (620 readings) unless
// range_max is given; an explicit limit wins.
TEST(RealCarmenLogOptions, AcesMaxRangeOverride) {
  const std::string path = MWF_SHARED_DIR "/data/carmen/aces-corrected.log.gz";
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/data absent: " << path << " not found";
  CarmenReadOptions opt;
  opt.max_range_m = 49.99;
  const CarmenLog log = ReadCarmenLog(path, opt);
  std::size_t dropped = 0;
  for (const LaserRecord& l : log.lasers) {
    EXPECT_DOUBLE_EQ(l.scan.range_max, 49.99);
    for (std::size_t i = 0; i < l.scan.size(); ++i) dropped += l.scan.IsValid(i) ? 0 : 1;
  }
  EXPECT_EQ(dropped, 620u);  // the readings of exactly 50 m
  EXPECT_FALSE(log.saturation_m.has_value());
  const CarmenLog detected = ReadCarmenLog(path);
  ASSERT_TRUE(detected.saturation_m.has_value());
  EXPECT_DOUBLE_EQ(*detected.saturation_m, 50.0);
  EXPECT_LT(detected.lasers.front().scan.range_max, 50.0);
  EXPECT_GT(detected.lasers.front().scan.range_max, 49.999);
}

// What the Radish logs state about their laser: all three give PARAM robot_frontlaser_offset (intel
// and aces 0.0, freiburg-101 -0.04 although its FLASER laser and odometry triples are equal in every
// scan: the corrected logs repeat one pose); only freiburg-101 gives a beam PARAM (resolution 0.5°).
TEST(RealCarmenLogLaser, MountAndUnitsAsStated) {
  struct Case {
    const char* file;
    double offset;
    const char* source;
    const char* fov_note;
  };
  const Case cases[] = {
      {"intel-corrected.log.gz", 0.0, "PARAM robot_frontlaser_offset 0.0; the FLASER laser pose vs odometry pose agrees (910 scans)",
       "no laser_front_laser_fov PARAM: 180° by the beam count (180 beams)"},
      {"aces-corrected.log.gz", 0.0, "PARAM robot_frontlaser_offset 0.0; the FLASER laser pose vs odometry pose agrees (440 scans)",
       "no laser_front_laser_fov PARAM: 180° by the beam count (180 beams)"},
      {"freiburg-101-corrected.log.gz", 0.0,
       "FLASER laser pose vs odometry pose (0, 0, 0) (constant over 292 scans), used over PARAM "
       "robot_frontlaser_offset -0.04, which differs",
       "no laser_front_laser_fov PARAM: 180° by the beam count (360 beams); laser_front_laser_resolution 0.5 read as "
       "degrees (0.5°: 360 beams span 180°)"},
  };
  for (const Case& c : cases) {
    const std::string path = std::string(MWF_SHARED_DIR "/data/carmen/") + c.file;
    if (!fs::exists(path)) GTEST_SKIP() << "../shared/data absent: " << path << " not found";
    const CarmenLog log = ReadCarmenLog(path);
    ASSERT_TRUE(log.laser_in_base.has_value()) << c.file;
    EXPECT_EQ(log.laser_in_base->x, c.offset) << c.file;
    EXPECT_EQ(log.laser_in_base->y, 0.0) << c.file;
    EXPECT_EQ(log.laser_in_base->theta, 0.0) << c.file;
    EXPECT_EQ(log.laser_in_base_source, c.source);
    EXPECT_EQ(log.fov_note, c.fov_note);
    EXPECT_TRUE(log.true_poses.empty()) << c.file;
  }
}

// intel re-written by CarmenWriter and read back: same scans (valid beams bit-exact), poses, odometry.
TEST(RealCarmenLogRoundTrip, IntelWriteRead) {
  const std::string path = MWF_SHARED_DIR "/data/carmen/intel-corrected.log.gz";
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/data absent: " << path << " not found";
  const CarmenLog a = ReadCarmenLog(path);
  const fs::path out = fs::temp_directory_path() / ("mwf_hw_intel_" + std::to_string(::getpid()) + ".log");
  {
    CarmenWriter w(out.string());
    for (const OdomRecord& o : a.odometry) w.WriteOdometry(o.odometry, o.accel);
    for (const LaserRecord& l : a.lasers) w.WriteLaser(l.scan, l.laser_pose, l.odom_pose);
    w.Close();
  }
  const CarmenLog b = ReadCarmenLog(out.string());
  ASSERT_EQ(b.lasers.size(), a.lasers.size());
  ASSERT_EQ(b.odometry.size(), a.odometry.size());
  for (std::size_t k = 0; k < a.lasers.size(); ++k) {
    const LaserScan& s = a.lasers[k].scan;
    const LaserScan& t = b.lasers[k].scan;
    ASSERT_EQ(t.angle_min, s.angle_min);
    ASSERT_EQ(t.angle_increment, s.angle_increment);
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(s.IsValid(i), t.IsValid(i));
      if (s.IsValid(i)) {
        ASSERT_EQ(s.ranges[i], t.ranges[i]);
      }
    }
    ASSERT_EQ(b.lasers[k].laser_pose.x, a.lasers[k].laser_pose.x);
    ASSERT_EQ(b.lasers[k].odom_pose.theta, a.lasers[k].odom_pose.theta);
    ASSERT_EQ(t.stamp_s, s.stamp_s);
  }
  EXPECT_EQ(b.odometry.back().odometry.pose.y, a.odometry.back().odometry.pose.y);
  fs::remove(out);
}

}  // namespace
}  // namespace mwf::carmen
