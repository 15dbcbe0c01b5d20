// TUM (`t x y z qx qy qz qw`) and `t x y theta` trajectory files.
#include "bench/export/trajectory_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "bench/export/map_io.hpp"

namespace mwf::exporter {
namespace {

std::FILE* OpenForWrite(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw ExportError(path + ": cannot open for writing: " + std::strerror(errno));
  return f;
}

void Close(std::FILE* f, const std::string& path) {
  if (std::fclose(f) != 0) throw ExportError(path + ": write failed");
}

// Calls fn(line_number, numbers) for every non-empty, non-comment line with >= min_fields numbers.
template <class Fn>
void ReadLines(const std::string& path, std::size_t min_fields, const char* expected, Fn fn) {
  std::ifstream in(path);
  if (!in) throw ExportError(path + ": cannot open: " + std::strerror(errno));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ss(line);
    std::string tok;
    std::vector<double> v;
    while (ss >> tok) {
      if (v.empty() && tok[0] == '#') break;
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(d)) {
        if (v.size() >= min_fields) break;  // further columns are ignored
        throw ExportError(path + ":" + std::to_string(n) + ": expected '" + expected + "', got '" + tok + "'");
      }
      v.push_back(d);
    }
    if (v.empty()) continue;
    if (v.size() < min_fields)
      throw ExportError(path + ":" + std::to_string(n) + ": expected '" + expected + "' (" +
                        std::to_string(min_fields) + " numbers), got " + std::to_string(v.size()));
    fn(v);
  }
}

}  // namespace

void WriteTum(const std::vector<StampedPose>& poses, const std::string& path) {
  std::FILE* f = OpenForWrite(path);
  std::fprintf(f, "# timestamp tx ty tz qx qy qz qw\n");
  for (const auto& p : poses) {
    const double h = 0.5 * p.pose.theta;
    std::fprintf(f, "%.9f %.6f %.6f 0.000000 0.000000 0.000000 %.9f %.9f\n", p.stamp_s, p.pose.x, p.pose.y,
                 std::sin(h), std::cos(h));
  }
  Close(f, path);
}

void WritePoseText(const std::vector<StampedPose>& poses, const std::string& path) {
  std::FILE* f = OpenForWrite(path);
  std::fprintf(f, "# t x y theta\n");
  for (const auto& p : poses) std::fprintf(f, "%.9f %.6f %.6f %.9f\n", p.stamp_s, p.pose.x, p.pose.y, p.pose.theta);
  Close(f, path);
}

std::vector<StampedPose> ReadTum(const std::string& path) {
  std::vector<StampedPose> out;
  ReadLines(path, 8, "t x y z qx qy qz qw", [&](const std::vector<double>& v) {
    // Yaw of a unit quaternion (x, y, z, w).
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    out.push_back({v[0], Pose2{v[1], v[2], yaw}});
  });
  return out;
}

std::vector<StampedPose> ReadPoseText(const std::string& path) {
  std::vector<StampedPose> out;
  ReadLines(path, 4, "t x y theta", [&](const std::vector<double>& v) { out.push_back({v[0], Pose2{v[1], v[2], v[3]}}); });
  return out;
}

}  // namespace mwf::exporter
