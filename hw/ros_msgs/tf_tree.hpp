// The fixed mounting of one frame on another from a bag's tf messages (tf2_msgs/TFMessage on /tf
// and /tf_static): the chain of parent → child transforms between two frames, composed in 3D and
// projected on the plane. Frame names are compared without a leading '/' (tf2's convention;
// "/base_link" and "base_link" are one frame).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/types/pose2.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/rosbag/bag_reader.hpp"

namespace mwf::ros_msgs {

// "/base_link" → "base_link".
std::string NormalizeFrameId(const std::string& frame);

// A frame mounted on another: the planar pose, the frames of the chain and how much the chain's
// transforms moved over the bag (0 for a truly static mount).
struct Mount {
  Pose2 pose;                       // target frame in the base frame: x, y and yaw about the base's z
  std::vector<std::string> chain;   // base, ..., target (the tree path, possibly via a common parent)
  double tilt_rad = 0.0;            // angle between the target's z axis and the base's z axis
  double max_shift_m = 0.0;         // largest change of a chain link's translation from its first value
  double max_turn_rad = 0.0;        // largest change of a chain link's rotation from its first value
  std::string Describe() const;     // "base_link -> left_laser (x 0.850 m, y 0.235 m, yaw 0.7348 rad = 42.10 deg)"
};

// The tf tree of a bag: for every child frame the first transform seen from its parent, with the
// largest later deviation of that link. A child published under two different parents makes the
// link ambiguous; FindMount refuses chains through it.
class TfTree {
 public:
  void Add(const TransformStamped& t);
  void Add(const TFMessage& m) {
    for (const TransformStamped& t : m.transforms) Add(t);
  }
  // The target frame in the base frame through the tree (up from both to their nearest common
  // ancestor), or nullopt when they are not connected. Throws std::runtime_error naming the frame
  // when the chain passes a child with two parents.
  std::optional<Mount> FindMount(const std::string& base, const std::string& target) const;
  bool Empty() const { return links_.empty(); }
  std::vector<std::string> Frames() const;  // every frame named, sorted

 private:
  struct Link {
    std::string parent;
    TransformStamped first;
    double max_shift_m = 0.0, max_turn_rad = 0.0;
    bool conflicting_parent = false;
  };
  std::map<std::string, Link> links_;  // by normalized child frame
};

// Reads every tf2_msgs/TFMessage on /tf and /tf_static (those of them the bag has) into a tree.
// Throws rosbag::BagError / DecodeError (naming topic and record time) on another type or bad bytes.
TfTree ReadTfTree(const rosbag::BagReader& bag);

}  // namespace mwf::ros_msgs
