// CARMEN text logs (the Radish / OpenSLAM format): reader of FLASER, ROBOTLASER1, RAWLASER1-4, ODOM,
// TRUEPOS and PARAM lines (gzip or plain), writer of PARAM / FLASER / ODOM / TRUEPOS lines that classic
// SLAM tools (GMapping) read.
//
// RAWLASERk lines (the CARMEN logger's raw scans of laser k, without poses) are used only when the log
// has no FLASER or ROBOTLASER1 line, since loggers write both for the same scans: then the scans of
// the lowest k become CarmenLog::lasers, each with the odometry pose interpolated from the ODOM lines
// at its timestamp (NaN = missing when no ODOM line brackets it within 1 s) and a NaN laser pose (the
// log gives no reference). Otherwise they are counted in raw_laser_lines and ignored.
//
// Beam geometry of FLASER lines (they carry only the range count n): the field of view is, in order of
// precedence, CarmenReadOptions::fov_rad, PARAM laser_front_laser_fov, else 270 deg when n is 541 or
// 1081 (UTM-30LX at 0.5 / 0.25 deg) and 180 deg otherwise. The scan is centred: angle_min = -fov/2.
// An odd n (181, 361, 541, 1081) spans both ends, increment = fov/(n-1); an even n (180, 360) is the
// SICK convention, increment = fov/n (180 beams over 180 deg = 1 deg). PARAM
// laser_front_laser_resolution, when present and positive, overrides the increment. Logs written by
// CarmenWriter also carry PARAM mwf_laser_angle_min_rad / mwf_laser_angle_increment_rad (exact values,
// used first). ROBOTLASER1 lines carry start angle, fov and resolution themselves (radians).
// Units of those two PARAMs: CARMEN's ini files give degrees (180, 0.5), but some logs write radians
// (3.14159). A field of view v is read as radians when v <= 2 pi + 0.001, as degrees when
// 7 < v <= 360 (every real scanner's degree FOV: 90, 100, 180, 240, 270, 360); any other value
// (not positive, between 2 pi + 0.001 and 7, above 360, not a number) is a CarmenError naming the
// PARAM line. A resolution r is read by the span it gives the line's n beams, s = r * (n - 1) for odd
// n, r * n for even n, with the same rule (s <= 2 pi + 0.001: radians; 7 < s <= 360: degrees; else
// error naming the PARAM and the FLASER line). CarmenLog::fov_note says which reading was taken.
//
// Laser mounting pose (CarmenLog::laser_in_base, the laser frame in the base frame): from PARAM
// robot_frontlaser_offset (x, metres ahead), robot_frontlaser_side_offset (y, metres left) and
// robot_frontlaser_angular_offset (theta, radians), the ones absent being 0, when any is present;
// else from the scans: FLASER lines give the laser pose (x y theta) and the odometry pose,
// ROBOTLASER1 lines the laser and the robot pose, so mount = pose^-1 * laser pose per scan. When that
// is the same for every scan with finite poses (within 1 mm and 0.001 rad of the first) it is the
// mount (their mean; equal triples are exactly the identity); when it varies, or no scan has poses,
// laser_in_base stays unset. When the PARAMs and constant per-scan poses disagree, the scans win: they
// are what the log's scans were placed with (freiburg-101's corrected log says
// robot_frontlaser_offset -0.04 but writes equal laser and odometry poses, its reference being the
// laser's). Either way laser_in_base_source says where the value came from, or why there is none.
// Range limits: range_max = CarmenReadOptions::max_range_m, else PARAM robot_front_laser_max, else
// 80 m (SICK logs write no-returns as 81.83 / 81.91 m, beyond that); range_min = 0.001 m (0 = error).
// In that last case a saturated scanner is detected: when the largest FLASER reading at or below
// 80 m occurs at least 10 times and in at least 0.1 % of all readings (measured ranges are spread,
// a no-return code repeats), readings of that value are no-returns: the FLASER scans' range_max
// is set just below it and CarmenLog::saturation_m records it (aces: 620 readings of exactly 50 m).
#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "core/types/pose2.hpp"

namespace mwf::carmen {

// A malformed log: "file:line: what was expected, what was found".
class CarmenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One FLASER, ROBOTLASER1 or RAWLASERk line: the scan (stamp_s = the line's timestamp), the laser pose
// given by the log (for the Radish "corrected" logs: the corrected reference pose), and the odometry
// pose (see above for RAWLASERk).
struct LaserRecord {
  LaserScan scan;
  Pose2 laser_pose;
  Pose2 odom_pose;
  double logger_timestamp_s = 0.0;
  std::string host;
  std::size_t line = 0;  // 1-based line in the file
  int raw_laser = 0;      // k of a RAWLASERk line, 0 for FLASER and ROBOTLASER1
};

// One TRUEPOS line (CARMEN's simulator ground truth, "TRUEPOS true_x true_y true_theta odom_x odom_y
// odom_theta timestamp host logger_timestamp"): the true base pose and the odometry pose at stamp_s.
struct TruePoseRecord {
  double stamp_s = 0.0;
  Pose2 true_pose;
  Pose2 odom_pose;
  double logger_timestamp_s = 0.0;
  std::string host;
  std::size_t line = 0;
};

// One ODOM line: odometry.pose, odometry.twist.vx = tv, twist.wz = rv, stamp = timestamp.
struct OdomRecord {
  Odometry odometry;
  double accel = 0.0;
  double logger_timestamp_s = 0.0;
  std::string host;
  std::size_t line = 0;
};

struct CarmenReadOptions {
  std::optional<double> fov_rad;      // overrides the FLASER field of view
  std::optional<double> max_range_m;  // overrides range_max
  bool skip_bad_lines = false;        // count malformed lines in bad_lines instead of throwing
};

// A whole log in file order.
struct CarmenLog {
  std::vector<LaserRecord> lasers;
  std::vector<OdomRecord> odometry;
  std::vector<std::pair<std::string, std::string>> params;  // PARAM name, value (file order)
  std::size_t comment_lines = 0;  // empty and '#' lines
  std::size_t neff_lines = 0;     // NEFF lines (ignored)
  std::size_t unknown_lines = 0;  // lines with other keywords (ignored)
  std::size_t raw_laser_lines = 0;  // RAWLASERk lines not used (see above)
  std::size_t bad_lines = 0;      // malformed lines skipped (only with skip_bad_lines)
  std::string first_bad_line;     // "file:line: ..." of the first skipped line
  std::optional<double> saturation_m;  // no-return value detected in the FLASER ranges (see above)
  std::vector<TruePoseRecord> true_poses;  // TRUEPOS lines in file order (empty when the log has none)
  // The laser frame in the base frame by the rule above, and where it comes from, e.g.
  // "PARAM robot_frontlaser_offset 0.2", "FLASER laser pose vs odometry pose (constant over 4400
  // scans)" or "not stated: ...".
  std::optional<Pose2> laser_in_base;
  std::string laser_in_base_source;
  // How the FLASER beam geometry was obtained, with the unit reading of each angle PARAM used, e.g.
  // "laser_front_laser_fov 3.14159 read as radians (180°)"; empty when the log has no FLASER line.
  std::string fov_note;

  // Value of the last PARAM `name`, or nullopt.
  std::optional<std::string> Param(std::string_view name) const;
};

// Reads `path` (gzip-compressed or plain text). Throws CarmenError naming file:line on a malformed
// line (unless skip_bad_lines), and on unreadable or corrupt gzip files.
CarmenLog ReadCarmenLog(const std::string& path, const CarmenReadOptions& options = {});
// Parses log text; `name` stands for the file in errors.
CarmenLog ParseCarmenLog(std::string_view text, const std::string& name,
                         const CarmenReadOptions& options = {});

// angle_min and angle_increment of an n-beam FLASER line by the rule at the top of this file (no
// PARAM lines considered); fov_rad overrides the count-based field of view.
std::pair<double, double> FlaserBeamGeometry(std::size_t n, std::optional<double> fov_rad = std::nullopt);

struct CarmenWriteOptions {
  std::string host = "mwf";
  bool gzip = false;  // gzip the output (zlib)
};

// Writes a CARMEN log line by line: the first WriteLaser also writes the PARAM lines of the beam
// geometry (laser_front_laser_fov, laser_front_laser_resolution, robot_front_laser_max and the exact
// mwf_laser_* values). All scans of one log must share that geometry (else CarmenError). Ranges that
// are no-returns are written as max(81.91, range_max + 1) m. Numbers use the shortest text that reads
// back bit-exactly.
class CarmenWriter {
 public:
  // Creates (truncates) `path`; throws CarmenError when it cannot be opened.
  explicit CarmenWriter(const std::string& path, CarmenWriteOptions options = {});
  ~CarmenWriter();  // closes, swallowing errors (call Close() to see them)
  CarmenWriter(const CarmenWriter&) = delete;
  CarmenWriter& operator=(const CarmenWriter&) = delete;

  // "PARAM name value host 0".
  void WriteParam(const std::string& name, const std::string& value);
  // "FLASER n r1..rn x y theta odom_x odom_y odom_theta t host t". The scan must be centred
  // (angle_min = -fov/2 as the reader infers it for its beam count) else CarmenError.
  void WriteLaser(const LaserScan& scan, const Pose2& laser_pose, const Pose2& odom_pose);
  // "ODOM x y theta tv rv accel t host t".
  void WriteOdometry(const Odometry& odom, double accel = 0.0);
  // "TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta t host t".
  void WriteTruePose(double stamp_s, const Pose2& true_pose, const Pose2& odom_pose);
  // The laser frame in the base frame as PARAM robot_frontlaser_offset, robot_frontlaser_side_offset
  // and robot_frontlaser_angular_offset (metres, metres, radians; exact values).
  void WriteLaserInBase(const Pose2& laser_in_base);
  // Flushes and closes; idempotent; throws CarmenError on I/O failure.
  void Close();

 private:
  void PutLine(const std::string& line);
  std::string path_;
  CarmenWriteOptions options_;
  std::FILE* file_ = nullptr;
  void* gz_ = nullptr;  // gzFile when gzip
  bool geometry_written_ = false;
  std::size_t beams_ = 0;
  double angle_min_ = 0.0, angle_increment_ = 0.0, range_max_ = 0.0;
};

}  // namespace mwf::carmen
