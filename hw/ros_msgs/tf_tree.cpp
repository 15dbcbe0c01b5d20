// tf chains between two frames (tf_tree.hpp).
#include "hw/ros_msgs/tf_tree.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "hw/ros_msgs/bag_io.hpp"

namespace mwf::ros_msgs {
namespace {

Eigen::Quaterniond Rotation(const TransformStamped& t) {
  Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  const double n = q.norm();
  return n > 0.0 ? Eigen::Quaterniond(q.coeffs() / n) : Eigen::Quaterniond::Identity();
}

Eigen::Isometry3d Isometry(const TransformStamped& t) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Rotation(t).toRotationMatrix();
  m.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return m;
}

}  // namespace

std::string NormalizeFrameId(const std::string& frame) {
  std::size_t i = 0;
  while (i < frame.size() && frame[i] == '/') ++i;
  return frame.substr(i);
}

std::string Mount::Describe() const {
  std::string path;
  for (const std::string& f : chain) path += (path.empty() ? "" : " -> ") + f;
  char buf[160];
  std::snprintf(buf, sizeof buf, " (x %.3f m, y %.3f m, yaw %.4f rad = %.2f deg)", pose.x, pose.y, pose.theta,
                pose.theta * 180.0 / M_PI);
  return path + buf;
}

void TfTree::Add(const TransformStamped& t) {
  const std::string child = NormalizeFrameId(t.child_frame_id), parent = NormalizeFrameId(t.header.frame_id);
  const auto it = links_.find(child);
  if (it == links_.end()) {
    links_.emplace(child, Link{parent, t});
    return;
  }
  Link& l = it->second;
  if (l.parent != parent) {
    l.conflicting_parent = true;
    return;
  }
  const Eigen::Vector3d d(t.translation.x - l.first.translation.x, t.translation.y - l.first.translation.y,
                          t.translation.z - l.first.translation.z);
  l.max_shift_m = std::max(l.max_shift_m, d.norm());
  l.max_turn_rad = std::max(l.max_turn_rad, Rotation(l.first).angularDistance(Rotation(t)));
}

std::vector<std::string> TfTree::Frames() const {
  std::set<std::string> s;
  for (const auto& [child, l] : links_) {
    s.insert(child);
    s.insert(l.parent);
  }
  return {s.begin(), s.end()};
}

std::optional<Mount> TfTree::FindMount(const std::string& base_in, const std::string& target_in) const {
  const std::string base = NormalizeFrameId(base_in), target = NormalizeFrameId(target_in);
  // Ancestors of a frame, nearest first, each with the frame's pose in it.
  struct Up {
    std::string frame;
    Eigen::Isometry3d pose;  // the start frame in `frame`
  };
  auto ancestors = [&](const std::string& start) {
    std::vector<Up> up{{start, Eigen::Isometry3d::Identity()}};
    std::set<std::string> seen{start};
    for (auto it = links_.find(start); it != links_.end(); it = links_.find(up.back().frame)) {
      if (it->second.conflicting_parent)
        throw std::runtime_error("tf: frame '" + it->first + "' is published under two parents ('" +
                                 it->second.parent + "' first): its mount is ambiguous");
      if (!seen.insert(it->second.parent).second) break;  // a cycle: stop at the repeat
      up.push_back({it->second.parent, Isometry(it->second.first) * up.back().pose});
    }
    return up;
  };
  const std::vector<Up> from_target = ancestors(target), from_base = ancestors(base);
  for (std::size_t b = 0; b < from_base.size(); ++b)
    for (std::size_t a = 0; a < from_target.size(); ++a) {
      if (from_base[b].frame != from_target[a].frame) continue;
      const Eigen::Isometry3d m = from_base[b].pose.inverse() * from_target[a].pose;  // target in base
      Mount mount;
      mount.pose = {m.translation().x(), m.translation().y(), std::atan2(m.linear()(1, 0), m.linear()(0, 0))};
      mount.tilt_rad = std::acos(std::clamp(m.linear()(2, 2), -1.0, 1.0));
      for (std::size_t k = 0; k <= b; ++k) mount.chain.push_back(from_base[k].frame);
      for (std::size_t k = a; k-- > 0;) mount.chain.push_back(from_target[k].frame);
      auto note = [&](const std::string& child) {
        const Link& l = links_.at(child);
        mount.max_shift_m = std::max(mount.max_shift_m, l.max_shift_m);
        mount.max_turn_rad = std::max(mount.max_turn_rad, l.max_turn_rad);
      };
      for (std::size_t k = 0; k < b; ++k) note(from_base[k].frame);
      for (std::size_t k = 0; k < a; ++k) note(from_target[k].frame);
      return mount;
    }
  return std::nullopt;
}

TfTree ReadTfTree(const rosbag::BagReader& bag) {
  TfTree tree;
  for (const char* topic : {"/tf_static", "/tf"}) {
    if (bag.FindConnection(topic) == nullptr) continue;
    for (const Stamped<TFMessage>& m : ReadTopic<TFMessage>(bag, topic)) tree.Add(m.msg);
  }
  return tree;
}

}  // namespace mwf::ros_msgs
