// Leg detections and people tracks, the outputs of perception and tracking.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mwf {

// One cluster classified as a leg: centre (m, in the frame of the scan it came from, or the odometry
// frame once the tracker has moved it there) and the forest's vote fraction in [0, 1].
struct LegDetection {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double confidence = 0.0;
};

// A tracked person (paper II-A): stable id, position (m) and velocity (m/s) in the tracking frame,
// 2x2 position covariance (m²) and track confidence c_k in [0, 1].
struct PersonTrack {
  std::uint32_t id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  double confidence = 0.0;
};

// A region where a person is expected although it may stand still (tracking frame): the capsule of
// points within radius_m of the segment from..to, plus the wedge of points within |to − from| +
// radius_m of `from` and at most half_angle_rad off the direction from → to. The follower sets it
// while its target is lost (from the last-seen position along the heading; the wedge covers a turn
// the target made out of sight); the tracker then may start a standing person inside it
// (tracking/tracker.hpp).
struct ExpectedPersonRegion {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  double half_angle_rad = 0.0;

  bool Contains(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d seg = to - from, rel = p - from;
    const double len2 = seg.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp(rel.dot(seg) / len2, 0.0, 1.0) : 0.0;
    if ((p - (from + t * seg)).norm() <= radius_m) return true;
    const double len = std::sqrt(len2), dist = rel.norm();
    if (len == 0.0 || half_angle_rad <= 0.0 || dist > len + radius_m) return false;
    return rel.dot(seg) >= std::cos(half_angle_rad) * dist * len;
  }
};

}  // namespace mwf
