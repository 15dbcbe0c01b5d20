// Velocity commands and odometry, SI units.
#pragma once

#include "core/types/pose2.hpp"

namespace mwf {

// Body-frame velocity: vx forward, vy left (m/s; zero for a differential base), wz yaw rate (rad/s).
struct Twist {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

// Pose of the base in the odometry frame at stamp_s, and the body-frame velocity it measured.
struct Odometry {
  double stamp_s = 0.0;
  Pose2 pose;
  Twist twist;
};

}  // namespace mwf
