// Odometry at a scan's time from a stream of odometry messages (ROS bags, CARMEN ODOM lines).
#pragma once

#include <vector>

#include "core/types/motion.hpp"

namespace mwf {

// Odometry at time t (stamp_s = t, twist zero) from `odom`, sorted by stamp: linear interpolation
// between the bracketing messages (position along their relative motion, heading by its turn). The
// pose is NaN ("missing", which the SLAM back ends recover from) when t lies after the last message,
// before the first by more than 0.05 s, or in a gap of more than max_gap_s between two.
Odometry InterpolateOdometry(const std::vector<Odometry>& odom, double t, double max_gap_s = 1.0);

}  // namespace mwf
