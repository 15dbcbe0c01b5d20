// Topic names of mwf's run bags (out/<scenario>/<run>/log.bag) and their message types.
#pragma once

namespace mwf::ros_msgs {

inline constexpr const char* kScanTopic = "/scan";                    // sensor_msgs/LaserScan, frame "laser"
inline constexpr const char* kScanFilteredTopic = "/scan_filtered";   // sensor_msgs/LaserScan, people removed
inline constexpr const char* kOdomTopic = "/odom";                    // nav_msgs/Odometry, odom -> base_link
inline constexpr const char* kTfTopic = "/tf";                        // tf2_msgs/TFMessage
inline constexpr const char* kCmdVelTopic = "/cmd_vel";               // geometry_msgs/Twist
inline constexpr const char* kPeopleTopic = "/people";                // leg_tracker/PersonArray, tracked people
inline constexpr const char* kLegsTopic = "/legs";                    // geometry_msgs/PoseArray, detected legs

// Ground truth from the simulator (never fed to core/):
// true robot pose in the world frame "map" (child "base_link_truth"), nav_msgs/Odometry with the true
// body twist, one per scan.
inline constexpr const char* kTruthOdomTopic = "/truth/odom";
// every person: leg_tracker/PersonArray in "map"; position = midpoint of the legs, orientation = walking
// heading, id = scenario person index; one per scan.
inline constexpr const char* kTruthPeopleTopic = "/truth/people";
// every leg: geometry_msgs/PoseArray in "map", two poses per person in /truth/people order (left, right);
// one per scan.
inline constexpr const char* kTruthLegsTopic = "/truth/legs";
// every person as /truth/people but in the scan's own frame (header.frame_id = the scan's, stamp =
// the scan's), one per scan: what `mwf eval-tracking BAG --truth-topic /truth/people_laser` scores.
inline constexpr const char* kTruthPeopleLaserTopic = "/truth/people_laser";
// per-beam labels of each /scan: mwf_msgs/BeamLabels with the scan's header.
inline constexpr const char* kTruthScanLabelsTopic = "/truth/scan_labels";

}  // namespace mwf::ros_msgs
