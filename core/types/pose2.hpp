// SE(2) pose: position (m) and heading (rad) of a frame in a parent frame.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace mwf {

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

// Pose of a child frame in a parent frame: x, y in metres, theta in radians.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  // this ∘ other: `other` given in this frame, result in this frame's parent.
  Pose2 operator*(const Pose2& o) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, WrapAngle(theta + o.theta)};
  }
  // The parent frame expressed in this frame.
  Pose2 Inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, WrapAngle(-theta)};
  }
  // Maps points given in this frame into the parent frame, with the rotation computed once (for
  // mapping many points: Mapping() outside the loop).
  struct PointMap {
    double x, y, c, s;
    Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
      return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
    }
  };
  PointMap Mapping() const { return {x, y, std::cos(theta), std::sin(theta)}; }
  // Maps a point given in this frame into the parent frame.
  Eigen::Vector2d Transform(const Eigen::Vector2d& p) const { return Mapping()(p); }
  Eigen::Vector2d Translation() const { return {x, y}; }
  Eigen::Matrix3d Matrix() const {
    Eigen::Matrix3d m;
    const double c = std::cos(theta), s = std::sin(theta);
    m << c, -s, x, s, c, y, 0, 0, 1;
    return m;
  }
  static Pose2 FromMatrix(const Eigen::Matrix3d& m) { return {m(0, 2), m(1, 2), std::atan2(m(1, 0), m(0, 0))}; }
  bool operator==(const Pose2&) const = default;
};

// Relative motion a⁻¹ ∘ b: pose b expressed in frame a.
inline Pose2 Between(const Pose2& a, const Pose2& b) { return a.Inverse() * b; }

// All three components finite (a NaN pose stands for missing odometry).
inline bool IsFinite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace mwf
