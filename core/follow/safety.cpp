#include "core/follow/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/types/beam_directions.hpp"

namespace mwf::follow {

namespace {

// The scan's valid points in the base frame, without those near the followed person: computed once
// per scan, as a search over headings asks for the free distance along up to 25 corridors.
std::vector<Eigen::Vector2d> ObstaclePoints(const LaserScan& scan, const Pose2& laser_in_base,
                                            const std::optional<Eigen::Vector2d>& target_in_base,
                                            const SafetyConfig& c) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.size());
  const Pose2::PointMap to_base = laser_in_base.Mapping();
  const auto dirs = BeamDirections::Of(scan);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const Eigen::Vector2d p = to_base(dirs->Point(scan, i));
    if (target_in_base && (p - *target_in_base).norm() < c.target_exclusion_radius_m) continue;
    points.push_back(p);
  }
  return points;
}

double FreeDistanceOf(const std::vector<Eigen::Vector2d>& points, double heading_rad, const SafetyConfig& c) {
  const double half = c.footprint_half_width_m + c.lateral_margin_m;
  const double ch = std::cos(heading_rad), sh = std::sin(heading_rad);
  double free = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : points) {
    // Point in the corridor's frame (x along the heading).
    const double x = ch * p.x() + sh * p.y(), y = -sh * p.x() + ch * p.y();
    if (x <= c.footprint_front_m - 0.05 || std::abs(y) > half) continue;
    free = std::min(free, x - c.footprint_front_m);
  }
  return free;
}

}  // namespace

double FreeDistance(const LaserScan& scan, const Pose2& laser_in_base, double heading_rad,
                    const std::optional<Eigen::Vector2d>& target_in_base, const SafetyConfig& c) {
  return FreeDistanceOf(ObstaclePoints(scan, laser_in_base, target_in_base, c), heading_rad, c);
}

double SteerAroundObstacles(const LaserScan& scan, const Pose2& laser_in_base, double desired, double needed_m,
                            const std::optional<Eigen::Vector2d>& target_in_base, const SafetyConfig& c,
                            double max_dev, double step) {
  const std::vector<Eigen::Vector2d> points = ObstaclePoints(scan, laser_in_base, target_in_base, c);
  if (FreeDistanceOf(points, desired, c) >= needed_m) return desired;
  for (double dev = step; dev <= max_dev + 1e-9; dev += step)
    for (const double sign : {1.0, -1.0}) {
      const double h = desired + sign * dev;
      if (FreeDistanceOf(points, h, c) >= needed_m) return h;
    }
  return desired;
}

SafetyResult LimitForSafety(const Twist& command, const LaserScan& scan, const Pose2& laser_in_base,
                            const std::optional<Eigen::Vector2d>& target_in_base, const SafetyConfig& c) {
  SafetyResult r;
  r.command = command;
  r.command.vy = 0.0;
  if (r.command.vx < 0.0) {
    r.command.vx = 0.0;
    r.limited = true;
  }
  const double free = FreeDistance(scan, laser_in_base, 0.0, target_in_base, c);
  r.free_distance_m = free;
  if (r.command.vx > 0.0 && std::isfinite(free)) {
    const double span = std::max(1e-6, c.slow_distance_m - c.stop_distance_m);
    const double ramp = std::clamp((free - c.stop_distance_m) / span, 0.0, 1.0);
    const double brake = std::sqrt(2.0 * c.max_decel_mps2 * std::max(0.0, free - c.stop_distance_m));
    const double vmax = std::min(ramp * r.command.vx, brake);
    if (vmax < r.command.vx) {
      r.command.vx = vmax;
      r.limited = true;
    }
  }
  return r;
}

}  // namespace mwf::follow
