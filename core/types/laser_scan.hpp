// A planar laser scan with the semantics of ROS sensor_msgs/LaserScan.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace mwf {

// Beam i points at angle_min + i * angle_increment (rad, counter-clockwise, in the sensor frame) and
// measured ranges[i] (m). A range that is NaN, infinite or outside [range_min, range_max] is a
// no-return, never a point. stamp_s is the time of the first beam; time_increment_s the time between
// beams; scan_time_s the period between scans (all in sensor or sim seconds).
struct LaserScan {
  double stamp_s = 0.0;
  std::string frame_id = "laser";
  double angle_min = 0.0;
  double angle_max = 0.0;
  double angle_increment = 0.0;
  double time_increment_s = 0.0;
  double scan_time_s = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
  std::vector<float> intensities;  // empty or one per range

  bool IsValid(std::size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r <= range_max;
  }
  double Angle(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  // Point of beam i in the sensor frame (only meaningful when IsValid(i)).
  Eigen::Vector2d Point(std::size_t i) const {
    const double a = Angle(i);
    return {ranges[i] * std::cos(a), ranges[i] * std::sin(a)};
  }
  std::size_t size() const { return ranges.size(); }
};

// Checks the header of a scan (a finite stamp) and its range count against it (angle_max ≈ angle_min + (n-1)·increment,
// increment non-zero, limits ordered, intensities empty or matching). Returns an error text, or
// nullopt when consistent. Recorded scans from real drivers are accepted within half a beam.
std::optional<std::string> CheckScanConsistency(const LaserScan& scan);

}  // namespace mwf
