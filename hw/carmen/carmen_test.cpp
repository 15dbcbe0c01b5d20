// Unit tests of the CARMEN log reader/writer on hand-made logs: line parsing, beam geometry rule,
// write -> read round trips (plain and gzip), bad lines named by file:line, corrupt gzip.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hw/carmen/carmen_log.hpp"

namespace mwf::carmen {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

// A per-process scratch folder, removed when the test program exits.
fs::path TempDir() {
  struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("mwf_hw_carmen_test_" + std::to_string(::getpid()));
    ~Scratch() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  fs::create_directories(scratch.dir);
  return scratch.dir;
}

TEST(CarmenGeometry, CountRule) {
  auto [a180, i180] = FlaserBeamGeometry(180);
  EXPECT_DOUBLE_EQ(a180, -90 * kDeg);
  EXPECT_DOUBLE_EQ(i180, 1 * kDeg);
  auto [a181, i181] = FlaserBeamGeometry(181);
  EXPECT_DOUBLE_EQ(a181, -90 * kDeg);
  EXPECT_DOUBLE_EQ(i181, 1 * kDeg);
  auto [a360, i360] = FlaserBeamGeometry(360);
  EXPECT_DOUBLE_EQ(a360, -90 * kDeg);
  EXPECT_DOUBLE_EQ(i360, 0.5 * kDeg);
  EXPECT_DOUBLE_EQ(FlaserBeamGeometry(361).second, 0.5 * kDeg);
  auto [a541, i541] = FlaserBeamGeometry(541);
  EXPECT_DOUBLE_EQ(a541, -135 * kDeg);
  EXPECT_DOUBLE_EQ(i541, 0.5 * kDeg);
  EXPECT_DOUBLE_EQ(FlaserBeamGeometry(1081).second, 0.25 * kDeg);
  auto [a100, i100] = FlaserBeamGeometry(401, 100 * kDeg);
  EXPECT_DOUBLE_EQ(a100, -50 * kDeg);
  EXPECT_DOUBLE_EQ(i100, 0.25 * kDeg);
}

TEST(CarmenParse, RadishStyleLines) {
  const std::string text =
      "# message formats defined: PARAM SYNC ODOM FLASER\n"
      "PARAM robot_front_laser_max 80.99 nohost 0\n"
      "\n"
      "ODOM 0.5 -0.25 0.1 0.3 -0.05 0 156.5 pippo 156.5\n"
      "FLASER 4 1.0 2.5 81.91 0.0 1 2 0.5 1.1 2.1 0.6 158.4 pippo 158.41\n"
      "NEFF 30\n"
      "RLASER 1 2 3\n";
  const CarmenLog log = ParseCarmenLog(text, "mem.log");
  ASSERT_EQ(log.lasers.size(), 1u);
  ASSERT_EQ(log.odometry.size(), 1u);
  EXPECT_EQ(log.neff_lines, 1u);
  EXPECT_EQ(log.unknown_lines, 1u);
  EXPECT_EQ(log.comment_lines, 2u);
  EXPECT_EQ(log.Param("robot_front_laser_max"), "80.99");
  const LaserRecord& l = log.lasers[0];
  EXPECT_EQ(l.line, 5u);
  EXPECT_EQ(l.scan.ranges, (std::vector<float>{1.0f, 2.5f, 81.91f, 0.0f}));
  EXPECT_DOUBLE_EQ(l.scan.angle_min, -90 * kDeg);
  EXPECT_DOUBLE_EQ(l.scan.angle_increment, 45 * kDeg);
  EXPECT_DOUBLE_EQ(l.scan.range_max, 80.99);
  EXPECT_TRUE(l.scan.IsValid(0));
  EXPECT_FALSE(l.scan.IsValid(2));  // 81.91: the SICK no-return value, beyond range_max
  EXPECT_FALSE(l.scan.IsValid(3));  // 0: error reading
  EXPECT_DOUBLE_EQ(l.laser_pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(l.odom_pose.y, 2.1);
  EXPECT_DOUBLE_EQ(l.scan.stamp_s, 158.4);
  EXPECT_DOUBLE_EQ(l.logger_timestamp_s, 158.41);
  EXPECT_EQ(l.host, "pippo");
  const OdomRecord& o = log.odometry[0];
  EXPECT_DOUBLE_EQ(o.odometry.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(o.odometry.twist.vx, 0.3);
  EXPECT_DOUBLE_EQ(o.odometry.twist.wz, -0.05);
  EXPECT_DOUBLE_EQ(o.odometry.stamp_s, 156.5);
}

TEST(CarmenParse, ParamsAndOverridesSetTheGeometry) {
  const std::string text =
      "FLASER 3 1 1 1 0 0 0 0 0 0 1.0\n"
      "PARAM laser_front_laser_fov 100 h 0\n"
      "PARAM laser_front_laser_resolution 50 h 0\n";
  const CarmenLog log = ParseCarmenLog(text, "p.log");
  EXPECT_DOUBLE_EQ(log.lasers.at(0).scan.angle_min, -50 * kDeg);
  EXPECT_DOUBLE_EQ(log.lasers.at(0).scan.angle_increment, 50 * kDeg);
  CarmenReadOptions opt;
  opt.fov_rad = 40 * kDeg;
  opt.max_range_m = 5.0;
  const CarmenLog o = ParseCarmenLog(text, "p.log", opt);
  EXPECT_DOUBLE_EQ(o.lasers.at(0).scan.angle_min, -20 * kDeg);
  EXPECT_DOUBLE_EQ(o.lasers.at(0).scan.angle_increment, 20 * kDeg);
  EXPECT_DOUBLE_EQ(o.lasers.at(0).scan.range_max, 5.0);
}

// A scanner that writes no-returns as its maximum (here 30 m) without saying so in a PARAM: the
// repeated maximum is detected; a maximum that occurs once is a measurement and stays valid.
TEST(CarmenParse, DetectsASaturationValueOnlyWhenItRepeats) {
  std::string text;
  for (int i = 0; i < 12; ++i) text += "FLASER 4 1.0 2.5 30.0 3.25 0 0 0 0 0 0 " + std::to_string(i) + " h 0\n";
  const CarmenLog sat = ParseCarmenLog(text, "sat.log");
  ASSERT_TRUE(sat.saturation_m.has_value());
  EXPECT_DOUBLE_EQ(*sat.saturation_m, 30.0);
  EXPECT_FALSE(sat.lasers[0].scan.IsValid(2));
  EXPECT_TRUE(sat.lasers[0].scan.IsValid(3));
  std::string once = "FLASER 4 1.0 2.5 30.0 3.25 0 0 0 0 0 0 0 h 0\n";
  for (int i = 1; i < 12; ++i) once += "FLASER 4 1.0 2.5 7.5 3.25 0 0 0 0 0 0 " + std::to_string(i) + " h 0\n";
  const CarmenLog measured = ParseCarmenLog(once, "once.log");
  EXPECT_FALSE(measured.saturation_m.has_value());
  EXPECT_TRUE(measured.lasers[0].scan.IsValid(2));
  // A range limit in a PARAM (or the options) is taken as given.
  const CarmenLog param = ParseCarmenLog("PARAM robot_front_laser_max 40 nohost 0\n" + text, "param.log");
  EXPECT_FALSE(param.saturation_m.has_value());
  EXPECT_TRUE(param.lasers[0].scan.IsValid(2));
}

TEST(CarmenParse, RobotLaser1) {
  const std::string text =
      "ROBOTLASER1 0 -1.5 3.0 0.75 30 0.01 0 5 1 2 3 4 5 0 0.1 0.2 0.3 1 2 3 0.5 0.1 0.2 0.3 0.4 12.5 host 12.6\n";
  const CarmenLog log = ParseCarmenLog(text, "r.log");
  ASSERT_EQ(log.lasers.size(), 1u);
  const LaserScan& s = log.lasers[0].scan;
  EXPECT_EQ(s.ranges.size(), 5u);
  EXPECT_DOUBLE_EQ(s.angle_min, -1.5);
  EXPECT_DOUBLE_EQ(s.angle_increment, 0.75);
  EXPECT_DOUBLE_EQ(s.angle_max, 1.5);
  EXPECT_DOUBLE_EQ(s.range_max, 30);
  EXPECT_DOUBLE_EQ(log.lasers[0].laser_pose.y, 0.2);
  EXPECT_DOUBLE_EQ(log.lasers[0].odom_pose.x, 1);
  EXPECT_DOUBLE_EQ(s.stamp_s, 12.5);
}

// A log of the CARMEN logger's raw lines only: the scans of the lowest RAWLASERk, their odometry
// interpolated from the ODOM lines, no reference pose; other lasers counted, not used.
TEST(CarmenParse, RawLaserLinesAloneAreTheScansWithInterpolatedOdometry) {
  const std::string text =
      "ODOM 0 0 0 0 0 0 10.0 host 10.0\n"
      "RAWLASER2 0 -1.5 3.0 0.75 30 0.01 0 5 9 9 9 9 9 0 10.5 host 10.5\n"
      "RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 5 1 2 3 4 5 5 7 7 7 7 7 10.5 host 10.5\n"
      "ODOM 1 2 0.4 0 0 0 11.0 host 11.0\n"
      "RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 0 11.0 host 11.0\n"
      "RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 0 12.5\n";
  const CarmenLog log = ParseCarmenLog(text, "raw.log");
  ASSERT_EQ(log.lasers.size(), 3u);
  EXPECT_EQ(log.raw_laser_lines, 1u);
  const LaserRecord& a = log.lasers[0];
  EXPECT_EQ(a.line, 3u);
  EXPECT_EQ(a.raw_laser, 1);
  EXPECT_EQ(a.scan.ranges, (std::vector<float>{1, 2, 3, 4, 5}));
  EXPECT_EQ(a.scan.intensities, (std::vector<float>{7, 7, 7, 7, 7}));
  EXPECT_DOUBLE_EQ(a.scan.angle_min, -1.5);
  EXPECT_DOUBLE_EQ(a.scan.angle_increment, 0.75);
  EXPECT_DOUBLE_EQ(a.scan.range_max, 30);
  EXPECT_DOUBLE_EQ(a.scan.stamp_s, 10.5);
  EXPECT_TRUE(std::isnan(a.laser_pose.x));
  // Halfway between the ODOM lines: half their relative motion (a turn of 0.2 rad).
  EXPECT_NEAR(a.odom_pose.theta, 0.2, 1e-12);
  EXPECT_GT(a.odom_pose.x, 0.4);
  EXPECT_LT(a.odom_pose.x, 0.6);
  EXPECT_DOUBLE_EQ(log.lasers[1].odom_pose.x, 1.0);    // at an ODOM line's time: its pose
  EXPECT_TRUE(std::isnan(log.lasers[2].odom_pose.x));  // after the last ODOM line: missing
  EXPECT_TRUE(log.lasers[2].host.empty());
}

TEST(CarmenParse, RawLaserLinesBesideFlaserLinesAreIgnored) {
  const std::string text =
      "RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 0 11.0 host 11.0\n"
      "FLASER 2 1.0 2.5 0 0 0 0 0 0 11.0 host 11.0\n";
  const CarmenLog log = ParseCarmenLog(text, "both.log");
  ASSERT_EQ(log.lasers.size(), 1u);
  EXPECT_EQ(log.lasers[0].raw_laser, 0);
  EXPECT_EQ(log.raw_laser_lines, 1u);
}

void ExpectError(const std::string& text, const std::string& expect) {
  try {
    ParseCarmenLog(text, "bad.log");
    FAIL() << "no error for: " << text;
  } catch (const CarmenError& e) {
    EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
  }
}

TEST(CarmenErrors, BadLinesNamedByLine) {
  ExpectError("ODOM 1 2 3\n", "bad.log:1: ODOM: expected ODOM x y theta tv rv accel timestamp");
  ExpectError("# ok\nODOM 1 2 x 0 0 0 5\n", "bad.log:2: ODOM: expected a number for theta, found 'x'");
  ExpectError("\n\nFLASER 180 1 2 3\n", "bad.log:3: FLASER: expected FLASER with 180 ranges");
  ExpectError("FLASER -3 1 2 3\n", "bad.log:1: FLASER: expected a count 0..100000 for the beam count, found '-3'");
  ExpectError("FLASER 99999999999 1\n", "bad.log:1: FLASER: expected a count");
  ExpectError("FLASER 2 1 2 0 0 0 0 0 0 nan?\n", "bad.log:1: FLASER: expected a number for timestamp");
  ExpectError("PARAM lonely\n", "bad.log:1: PARAM: expected 'PARAM name value");
  // Times must be finite: a NaN stamp would switch off every later ordering check.
  ExpectError("FLASER 2 1 2 0 0 0 0 0 0 nan\n", "bad.log:1: FLASER: expected a finite timestamp, found 'nan'");
  ExpectError("ODOM 1 2 3 0 0 0 inf\n", "bad.log:1: ODOM: expected a finite timestamp, found 'inf'");
  ExpectError("RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 0\n", "bad.log:1: RAWLASER1: expected RAWLASER1 with a timestamp");
  ExpectError("RAWLASER3 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 4 1\n", "bad.log:1: RAWLASER3: expected RAWLASER3 with 4 remissions");
  ExpectError("RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 2 1 2 0 nan\n", "bad.log:1: RAWLASER1: expected a finite timestamp");
  ExpectError("FLASER 2 1 2 0 0 0 0 0 0 5 host -inf\n", "bad.log:1: FLASER: expected a finite logger timestamp");
  ExpectError("PARAM laser_front_laser_fov 1e308\nFLASER 2 1 2 0 0 0 0 0 0 5\n",
              "bad.log:1: PARAM laser_front_laser_fov '1e308' (read for the FLASER line 2): expected a field of "
              "view in radians (0 < v <= 2 pi) or degrees (7 < v <= 360), found above 360 degrees");
  ExpectError("PARAM laser_front_laser_fov -180\nFLASER 2 1 2 0 0 0 0 0 0 5\n",
              "bad.log:1: PARAM laser_front_laser_fov '-180' (read for the FLASER line 2): expected a field of "
              "view in radians (0 < v <= 2 pi) or degrees (7 < v <= 360), found not a positive angle");
}

TEST(CarmenErrors, SkipBadLinesCountsThem) {
  CarmenReadOptions opt;
  opt.skip_bad_lines = true;
  const CarmenLog log = ParseCarmenLog("ODOM 1 2 3 0 0 0 5\nODOM junk\nODOM 1 2 3 0 0 0 6\n", "s.log", opt);
  EXPECT_EQ(log.odometry.size(), 2u);
  EXPECT_EQ(log.bad_lines, 1u);
  EXPECT_NE(log.first_bad_line.find("s.log:2:"), std::string::npos) << log.first_bad_line;
}

LaserScan MakeScan(std::size_t n, double fov_deg, double t) {
  LaserScan s;
  const auto [a, inc] = FlaserBeamGeometry(n, fov_deg * kDeg);
  s.stamp_s = t;
  s.angle_min = a;
  s.angle_increment = inc;
  s.angle_max = a + static_cast<double>(n - 1) * inc;
  s.range_min = 0.1;
  s.range_max = 30.0;
  for (std::size_t i = 0; i < n; ++i) s.ranges.push_back(0.1f + 0.001f * static_cast<float>((i * 7919) % 29000));
  s.ranges[3] = NAN;
  s.ranges[4] = 31.0f;
  return s;
}

void RoundTrip(bool gzip, std::size_t n, double fov_deg) {
  const fs::path p = TempDir() / (std::string("rt_") + (gzip ? "gz" : "plain") + std::to_string(n) + ".log");
  std::vector<LaserScan> scans;
  {
    CarmenWriteOptions opt;
    opt.gzip = gzip;
    CarmenWriter w(p.string(), opt);
    for (int k = 0; k < 5; ++k) {
      const double t = 0.025 * k + 1e-7;
      w.WriteOdometry({t, {0.1 * k, -0.2 * k, 0.3 - k}, {0.4, 0, -0.1}}, 0.0);
      scans.push_back(MakeScan(n, fov_deg, t));
      w.WriteLaser(scans.back(), {1.0 / 3.0, 0.1 * k, 0.7}, {0.2, 0.3 * k, -0.7});
    }
    w.Close();
  }
  const CarmenLog log = ReadCarmenLog(p.string());
  ASSERT_EQ(log.lasers.size(), 5u);
  ASSERT_EQ(log.odometry.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const LaserScan& a = scans[k];
    const LaserScan& b = log.lasers[k].scan;
    EXPECT_EQ(b.stamp_s, a.stamp_s);
    EXPECT_EQ(b.angle_min, a.angle_min);  // exact through the mwf_laser_* PARAM lines
    EXPECT_EQ(b.angle_increment, a.angle_increment);
    EXPECT_EQ(b.range_max, a.range_max);
    ASSERT_EQ(b.ranges.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(a.IsValid(i), b.IsValid(i)) << i;
      if (a.IsValid(i)) {
        EXPECT_EQ(a.ranges[i], b.ranges[i]) << i;
      }
    }
    EXPECT_EQ(log.lasers[k].laser_pose.x, 1.0 / 3.0);
    EXPECT_EQ(log.lasers[k].odom_pose.y, 0.3 * static_cast<double>(k));
    EXPECT_EQ(log.odometry[k].odometry.pose.theta, 0.3 - static_cast<double>(k));
    EXPECT_EQ(log.odometry[k].odometry.twist.wz, -0.1);
  }
  // A classic reader that ignores the mwf_* lines gets the same geometry from the standard PARAMs.
  CarmenLog classic = log;
  std::erase_if(classic.params, [](const auto& kv) { return kv.first.rfind("mwf_", 0) == 0; });
  EXPECT_EQ(classic.params.size(), 3u);
}

TEST(CarmenRoundTrip, Utm541PlainText) { RoundTrip(false, 541, 270); }
TEST(CarmenRoundTrip, Utm1081Gzip) { RoundTrip(true, 1081, 270); }
TEST(CarmenRoundTrip, Sick180Gzip) { RoundTrip(true, 180, 180); }

TEST(CarmenWriter, RejectsOffCentreAndMixedScans) {
  const fs::path p = TempDir() / "bad_w.log";
  CarmenWriter w(p.string());
  LaserScan s = MakeScan(541, 270, 0);
  s.angle_min += 0.1;
  EXPECT_THROW(w.WriteLaser(s, {}, {}), CarmenError);
  w.WriteLaser(MakeScan(541, 270, 0), {}, {});
  EXPECT_THROW(w.WriteLaser(MakeScan(1081, 270, 0), {}, {}), CarmenError);
  EXPECT_THROW(w.WriteParam("two words", "x"), CarmenError);
}

TEST(CarmenErrors, TruncatedAndCorruptGzip) {
  const fs::path p = TempDir() / "full.log.gz";
  {
    CarmenWriteOptions opt;
    opt.gzip = true;
    CarmenWriter w(p.string(), opt);
    for (int k = 0; k < 200; ++k) w.WriteLaser(MakeScan(361, 180, k), {}, {});
  }
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const fs::path cut = TempDir() / "cut.log.gz";
  {
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  try {
    ReadCarmenLog(cut.string());
    FAIL() << "truncated gzip read without error";
  } catch (const CarmenError& e) {
    EXPECT_NE(std::string(e.what()).find(cut.string() + ": corrupt or truncated"), std::string::npos) << e.what();
  }
  bytes[bytes.size() / 3] = static_cast<char>(bytes[bytes.size() / 3] ^ 0x55);
  {
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  EXPECT_THROW(ReadCarmenLog(cut.string()), CarmenError);
  EXPECT_THROW(ReadCarmenLog((TempDir() / "missing.log").string()), CarmenError);
}

}  // namespace
}  // namespace mwf::carmen
