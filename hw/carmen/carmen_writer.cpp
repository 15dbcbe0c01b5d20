// CARMEN log writer: PARAM, FLASER and ODOM lines (the subset GMapping's log reader and other classic
// SLAM tools read) and TRUEPOS lines (CARMEN's simulator ground truth), numbers in shortest round-trip
// form.
#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "hw/carmen/carmen_log.hpp"

namespace mwf::carmen {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

template <typename T>
void AppendNumber(std::string& out, T v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, p);
}

template <typename T>
std::string Num(T v) {
  std::string s;
  AppendNumber(s, v);
  return s;
}

}  // namespace

CarmenWriter::CarmenWriter(const std::string& path, CarmenWriteOptions options) : path_(path), options_(options) {
  if (options_.gzip) {
    gz_ = gzopen(path.c_str(), "wb");
    if (gz_ == nullptr) throw CarmenError(path + ": cannot create CARMEN log: " + std::strerror(errno));
  } else {
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw CarmenError(path + ": cannot create CARMEN log: " + std::strerror(errno));
  }
  PutLine("# CARMEN log written by mwf; message formats: PARAM ODOM FLASER TRUEPOS");
}

CarmenWriter::~CarmenWriter() {
  try {
    Close();
  } catch (const CarmenError&) {
    // Close() reports errors to callers who ask for them.
  }
}

void CarmenWriter::PutLine(const std::string& line) {
  if (file_ == nullptr && gz_ == nullptr) throw CarmenError(path_ + ": write after Close()");
  const std::string l = line + "\n";
  bool ok = false;
  if (gz_ != nullptr) {
    ok = gzwrite(static_cast<gzFile>(gz_), l.data(), static_cast<unsigned>(l.size())) == static_cast<int>(l.size());
  } else {
    ok = std::fwrite(l.data(), 1, l.size(), file_) == l.size();
  }
  if (!ok) throw CarmenError(path_ + ": write failed: " + std::strerror(errno));
}

void CarmenWriter::WriteParam(const std::string& name, const std::string& value) {
  if (name.empty() || value.empty() || name.find_first_of(" \t\n") != std::string::npos ||
      value.find_first_of(" \t\n") != std::string::npos) {
    throw CarmenError(path_ + ": PARAM name and value must be non-empty words, got '" + name + "' '" + value + "'");
  }
  PutLine("PARAM " + name + " " + value + " " + options_.host + " 0");
}

void CarmenWriter::WriteLaser(const LaserScan& scan, const Pose2& laser_pose, const Pose2& odom_pose) {
  const std::size_t n = scan.ranges.size();
  if (n == 0) throw CarmenError(path_ + ": cannot write an empty scan as FLASER");
  if (!geometry_written_) {
    const double fov = (n % 2 == 1) ? static_cast<double>(n - 1) * scan.angle_increment
                                    : static_cast<double>(n) * scan.angle_increment;
    if (!(std::abs(scan.angle_min + 0.5 * fov) <= 1e-6) || !(scan.angle_increment > 0.0)) {
      throw CarmenError(path_ + ": FLASER needs a centred scan with a positive increment (angle_min = -fov/2): got "
                        "angle_min " + Num(scan.angle_min) + " rad, increment " + Num(scan.angle_increment) +
                        " rad, " + std::to_string(n) + " beams");
    }
    beams_ = n;
    angle_min_ = scan.angle_min;
    angle_increment_ = scan.angle_increment;
    range_max_ = scan.range_max;
    WriteParam("laser_front_laser_fov", Num(fov * kRadToDeg));
    WriteParam("laser_front_laser_resolution", Num(scan.angle_increment * kRadToDeg));
    WriteParam("robot_front_laser_max", Num(scan.range_max));
    WriteParam("mwf_laser_beams", std::to_string(n));
    WriteParam("mwf_laser_angle_min_rad", Num(scan.angle_min));
    WriteParam("mwf_laser_angle_increment_rad", Num(scan.angle_increment));
    geometry_written_ = true;
  } else if (n != beams_ || scan.angle_min != angle_min_ || scan.angle_increment != angle_increment_ ||
             scan.range_max != range_max_) {
    throw CarmenError(path_ + ": all FLASER scans of a log must share beam count, angles and range_max (first: " +
                      std::to_string(beams_) + " beams, got " + std::to_string(n) + ")");
  }
  const float no_return = static_cast<float>(std::max(81.91, range_max_ + 1.0));
  std::string line = "FLASER " + std::to_string(n);
  line.reserve(n * 8 + 200);
  for (std::size_t i = 0; i < n; ++i) {
    line += ' ';
    AppendNumber(line, scan.IsValid(i) ? scan.ranges[i] : no_return);
  }
  for (double v : {laser_pose.x, laser_pose.y, laser_pose.theta, odom_pose.x, odom_pose.y, odom_pose.theta,
                   scan.stamp_s}) {
    line += ' ';
    AppendNumber(line, v);
  }
  line += " " + options_.host + " " + Num(scan.stamp_s);
  PutLine(line);
}

void CarmenWriter::WriteOdometry(const Odometry& odom, double accel) {
  std::string line = "ODOM";
  for (double v : {odom.pose.x, odom.pose.y, odom.pose.theta, odom.twist.vx, odom.twist.wz, accel, odom.stamp_s}) {
    line += ' ';
    AppendNumber(line, v);
  }
  line += " " + options_.host + " " + Num(odom.stamp_s);
  PutLine(line);
}

void CarmenWriter::WriteTruePose(double stamp_s, const Pose2& true_pose, const Pose2& odom_pose) {
  std::string line = "TRUEPOS";
  for (double v : {true_pose.x, true_pose.y, true_pose.theta, odom_pose.x, odom_pose.y, odom_pose.theta, stamp_s}) {
    line += ' ';
    AppendNumber(line, v);
  }
  line += " " + options_.host + " " + Num(stamp_s);
  PutLine(line);
}

void CarmenWriter::WriteLaserInBase(const Pose2& laser_in_base) {
  WriteParam("robot_frontlaser_offset", Num(laser_in_base.x));
  WriteParam("robot_frontlaser_side_offset", Num(laser_in_base.y));
  WriteParam("robot_frontlaser_angular_offset", Num(laser_in_base.theta));
}

void CarmenWriter::Close() {
  bool ok = true;
  if (gz_ != nullptr) {
    ok = gzclose(static_cast<gzFile>(gz_)) == Z_OK;
    gz_ = nullptr;
  }
  if (file_ != nullptr) {
    ok = std::fclose(file_) == 0;
    file_ = nullptr;
  }
  if (!ok) throw CarmenError(path_ + ": failed to finish the CARMEN log: " + std::strerror(errno));
}

}  // namespace mwf::carmen
