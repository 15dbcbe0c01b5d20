// Test/bench helper: parses FLASER lines of a CARMEN text log (until hw's reader lands). Format:
// FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph::testing {

struct CarmenScan {
  LaserScan scan;
  Pose2 laser_pose;  // first pose triple
  Pose2 odom_pose;   // second pose triple
};

// Parses one line; returns false for lines that are not FLASER or are truncated. Beams span 180°
// from -90°; ranges ≥ max_range_m are no-returns.
inline bool ParseFlaser(const std::string& line, double max_range_m, CarmenScan& out) {
  std::istringstream in(line);
  std::string tag;
  int n = 0;
  if (!(in >> tag) || tag != "FLASER" || !(in >> n) || n < 2 || n > 100000) return false;
  LaserScan& s = out.scan;
  s = LaserScan{};
  s.ranges.resize(n);
  for (int i = 0; i < n; ++i) {
    double r = 0;
    if (!(in >> r)) return false;
    s.ranges[i] = static_cast<float>(r);
  }
  double v[6], ts = 0;
  for (double& x : v) {
    if (!(in >> x)) return false;
  }
  if (!(in >> ts)) return false;
  s.stamp_s = ts;
  s.angle_min = -M_PI / 2;
  s.angle_increment = M_PI / n;
  s.angle_max = s.angle_min + (n - 1) * s.angle_increment;
  s.range_min = 0.01;
  s.range_max = static_cast<float>(max_range_m) - 1e-3;
  out.laser_pose = {v[0], v[1], v[2]};
  out.odom_pose = {v[3], v[4], v[5]};
  return true;
}

// All FLASER scans of a log given as text.
inline std::vector<CarmenScan> ParseCarmenText(const std::string& text, double max_range_m) {
  std::vector<CarmenScan> out;
  std::istringstream in(text);
  std::string line;
  CarmenScan s;
  while (std::getline(in, line)) {
    if (ParseFlaser(line, max_range_m, s)) out.push_back(s);
  }
  return out;
}

}  // namespace mwf::slam::graph::testing
