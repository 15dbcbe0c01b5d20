// Per-particle trajectories as a tree of shared nodes: a resampled particle shares its parent's
// history instead of copying it (GMapping's TNode tree).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/slam/slam.hpp"

namespace mwf::slam::rbpf {

struct PathNode {
  StampedPose pose;
  std::shared_ptr<PathNode> parent;

  PathNode(StampedPose p, std::shared_ptr<PathNode> up) : pose(p), parent(std::move(up)) {}
  PathNode(const PathNode&) = delete;
  PathNode& operator=(const PathNode&) = delete;
  // Unlinks an unshared chain iteratively so long paths do not overflow the stack.
  ~PathNode() {
    std::shared_ptr<PathNode> p = std::move(parent);
    while (p && p.use_count() == 1) p = std::move(p->parent);
  }
};

// Poses from the root to `head`, oldest first.
inline std::vector<StampedPose> PathOf(const PathNode* head) {
  std::vector<StampedPose> out;
  for (const PathNode* n = head; n != nullptr; n = n->parent.get()) out.push_back(n->pose);
  return {out.rbegin(), out.rend()};
}

}  // namespace mwf::slam::rbpf
