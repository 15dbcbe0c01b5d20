#include "agents/route_follower.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::agents {

RouteFollower::RouteFollower(const Eigen::Vector2d& start, double start_heading_rad,
                             const std::vector<Waypoint>& waypoints, const FollowerLimits& limits)
    : limits_(limits), start_heading_rad_(start_heading_rad) {
  // Vertex list without consecutive duplicates; each waypoint maps to its vertex.
  std::vector<Eigen::Vector2d> pts{start};
  std::vector<std::size_t> vertex_of;
  for (const Waypoint& w : waypoints) {
    if ((w.position - pts.back()).norm() > 1e-9) pts.push_back(w.position);
    vertex_of.push_back(pts.size() - 1);
  }
  path_ = Path(pts, limits_.turn_radius_m);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    stop_s_.push_back(path_.VertexArcLength(vertex_of[i]));
    speed_mps_.push_back(waypoints[i].speed_mps > 0.0 ? waypoints[i].speed_mps : limits_.default_speed_mps);
    pause_s_.push_back(std::max(0.0, waypoints[i].pause_s));
  }
}

double RouteFollower::TargetSpeed() const {
  if (next_ >= stop_s_.size()) return 0.0;
  const double a = limits_.accel_mps2;
  double v = speed_mps_[next_];
  // Brake for lower speeds ahead and for the next stop (a pause or the route's end).
  for (std::size_t j = next_; j < stop_s_.size(); ++j) {
    const double d = std::max(0.0, stop_s_[j] - s_m_);
    const bool stop = pause_s_[j] > 0.0 || j + 1 == stop_s_.size();
    const double v_after = stop ? 0.0 : speed_mps_[j + 1];
    v = std::min(v, std::sqrt(v_after * v_after + 2.0 * a * d));
    if (stop) break;
  }
  // Slow down for arcs within braking distance: v^2 * curvature <= lateral acceleration.
  const double horizon = s_m_ + (v * v) / (2.0 * a) + 1e-6;
  for (const Path::Arc& arc : path_.Arcs()) {
    if (arc.start_s_m + arc.length_m <= s_m_) continue;
    if (arc.start_s_m > horizon) break;
    const double v_arc = std::sqrt(limits_.lateral_accel_mps2 * arc.radius_m);
    v = std::min(v, std::sqrt(v_arc * v_arc + 2.0 * a * std::max(0.0, arc.start_s_m - s_m_)));
  }
  return std::max(v, limits_.min_speed_mps);
}

void RouteFollower::Step(double dt_s, bool hold) {
  if (dt_s <= 0.0) return;
  const double a = limits_.accel_mps2;
  if (pause_left_s_ > 0.0) {
    pause_left_s_ = std::max(0.0, pause_left_s_ - dt_s);
    v_mps_ = 0.0;
    return;
  }
  const double target = hold ? 0.0 : TargetSpeed();
  if (next_ >= stop_s_.size()) {
    v_mps_ = 0.0;
    return;
  }
  v_mps_ = std::clamp(target, v_mps_ - a * dt_s, v_mps_ + a * dt_s);
  v_mps_ = std::max(0.0, v_mps_);
  if (v_mps_ > 0.0) moved_ = true;
  double s = s_m_ + v_mps_ * dt_s;
  // Reach waypoints passed in this step; stop exactly at a pause or at the end.
  while (next_ < stop_s_.size() && s >= stop_s_[next_] - 1e-12) {
    const bool stop = pause_s_[next_] > 0.0 || next_ + 1 == stop_s_.size();
    const double here = stop_s_[next_];
    pause_left_s_ = pause_s_[next_];
    ++next_;
    if (stop) {
      s = here;
      v_mps_ = 0.0;
      break;
    }
  }
  s_m_ = std::min(s, path_.Length());
}

Eigen::Vector2d RouteFollower::Velocity() const {
  const double h = Heading();
  return v_mps_ * Eigen::Vector2d(std::cos(h), std::sin(h));
}

double RouteFollower::Heading() const {
  if (!moved_ || path_.Length() <= 0.0) return start_heading_rad_;
  return path_.HeadingAt(s_m_);
}

bool RouteFollower::Finished() const {
  return next_ >= stop_s_.size() && pause_left_s_ <= 0.0 && v_mps_ == 0.0;
}

}  // namespace mwf::agents
