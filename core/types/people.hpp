// Leg detections and people tracks, the outputs of perception and tracking.
#pragma once

#include <Eigen/Core>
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

}  // namespace mwf
