// Global SLAM (Hess et al. 2016, Sec. V): a sparse pose graph of scan nodes and submaps. Nodes are
// tied to the submaps they were inserted into and to their predecessor (from local SLAM), and to
// finished submaps by loop closures found with branch and bound (a window around the current
// estimate, and now and then the whole submap); Ceres optimises it every N nodes and at the end.
// Everything runs synchronously in AddNode(), so results never depend on timing.
#pragma once

#include <memory>
#include <vector>

#include "core/slam/graph/branch_and_bound.hpp"
#include "core/slam/graph/graph_slam_config.hpp"
#include "core/slam/graph/pose_graph_optimizer.hpp"
#include "core/slam/graph/submap.hpp"
#include "core/types/occupancy_grid.hpp"

namespace mwf::slam::graph {

struct PoseGraphCounters {
  int loop_closure_searches = 0;
  int loop_closures_accepted = 0;
  int loop_closures_rejected_low_score = 0;
  int global_searches = 0;
  int global_closures_accepted = 0;
  int optimizations = 0;
};

class PoseGraph {
 public:
  explicit PoseGraph(const GraphSlamConfig& config);

  // Adds a node (base pose in the local frame, matching points in the base frame) inserted into
  // `insertion.inserted`; `submaps` is the local builder's list of all submaps. Returns the node index.
  int AddNode(double stamp_s, const Pose2& local_pose, PointCloud points, const ActiveSubmaps::InsertResult& insertion,
              const std::vector<std::shared_ptr<Submap>>& submaps);
  // Optimises the whole graph now.
  void Optimize();

  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_submaps() const { return static_cast<int>(submaps_.size()); }
  const Pose2& NodeLocalPose(int i) const { return nodes_[i].local_pose; }
  const Pose2& NodeGlobalPose(int i) const { return nodes_[i].global_pose; }
  const Pose2& SubmapGlobalPose(int i) const { return submaps_[i].global_pose; }
  const PoseGraphCounters& counters() const { return counters_; }
  // Number of loop-closure constraints currently in the graph.
  int num_loop_constraints() const;
  // Map frame = global frame; a local pose maps to global via the latest correction.
  Pose2 LocalToGlobal(const Pose2& local) const { return global_from_local_ * local; }

  // Bytes held by all submaps' fine and coarse grids and the finished ones' loop-closure grids
  // (SubmapConfig::max_total_memory_mb).
  std::size_t GridMemoryBytes() const;

  // Combines all submaps' fine grids at their global poses into one grid at `resolution_m`, summing
  // the log-odds of the cells that cover each output cell (nearest neighbour); never-seen cells unknown.
  OccupancyGrid AssembleMap(double resolution_m) const;

 private:
  struct Node {
    double stamp_s;
    Pose2 local_pose, global_pose;
    PointCloud points;
    std::vector<int> submaps;
  };
  struct SubmapEntry {
    std::shared_ptr<const Submap> submap;
    Pose2 global_pose;
    bool finished = false;
    std::unique_ptr<PrecomputationGridStack> stack;
    int sample_counter = 0;
  };
  struct Constraint {
    int submap, node;
    Pose2 relative;  // node in submap frame
    bool loop;
  };

  void FinishSubmap(int submap);
  // Tries one loop closure of node vs finished submap; adds a constraint on success.
  void TryLoopClosure(int node, int submap, bool global_search);
  bool NodeInSubmap(int node, int submap) const;

  GraphSlamConfig config_;
  std::vector<Node> nodes_;
  std::vector<SubmapEntry> submaps_;
  std::vector<Constraint> constraints_;
  Pose2 global_from_local_;
  PoseGraphCounters counters_;
  int nodes_since_optimization_ = 0;
  int global_search_cursor_ = 0;
};

}  // namespace mwf::slam::graph
