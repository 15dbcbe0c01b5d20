// Odometry at a scan's time from a stream of odometry messages (ROS bags, CARMEN ODOM lines).
#pragma once

#include <vector>

#include "core/types/motion.hpp"

namespace mwf {

// The one interpolation formula of the project: the pose at time t between odometry a and b
// (a.stamp_s < b.stamp_s): a's pose composed with the fraction (t - a) / (b - a) of the relative
// motion from a to b (position along it, heading by its turn). Used by InterpolateOdometry (a whole
// recording) and pipeline::OdometryBuffer (a stream).
Pose2 InterpolatePose(const Odometry& a, const Odometry& b, double t);

// Odometry at time t (stamp_s = t, twist zero) from `odom`, sorted by stamp: linear interpolation
// between the bracketing messages (position along their relative motion, heading by its turn). The
// pose is NaN ("missing", which the SLAM back ends recover from) when t lies after the last message,
// before the first by more than 0.05 s, or in a gap of more than max_gap_s between two.
Odometry InterpolateOdometry(const std::vector<Odometry>& odom, double t, double max_gap_s = 1.0);

}  // namespace mwf
