#include "core/slam/graph/graph_slam.hpp"

#include <cmath>
#include <sstream>

namespace mwf::slam::graph {
namespace {

// The config, checked before any member is built from it.
const GraphSlamConfig& Validated(const GraphSlamConfig& config) {
  ValidateGraphSlamConfig(config);
  return config;
}

}  // namespace

GraphSlam::GraphSlam(const GraphSlamConfig& config) : config_(Validated(config)), local_(config), pose_graph_(config) {}

void GraphSlam::AddScan(const LaserScan& scan, const Odometry& odom) {
  if (CheckScanConsistency(scan) || !std::isfinite(scan.stamp_s) || (have_stamp_ && scan.stamp_s < last_stamp_s_)) {
    ++scans_skipped_;
    return;
  }
  const bool finite_odom = IsFinite(odom.pose);
  if (!finite_odom && scans_.empty()) {
    // The local frame starts at the first odometry pose: scans before it are dropped.
    ++odom_missing_;
    ++scans_skipped_;
    return;
  }
  have_stamp_ = true;
  last_stamp_s_ = scan.stamp_s;
  const RangeData data = ScanToRangeData(scan, config_.laser_in_base, config_.preprocess);
  LocalTrajectoryBuilder::Result r = local_.AddRangeData(scan.stamp_s, data, odom.pose);
  if (r.matched) ++scans_matched_;
  if (r.match_rejected) ++local_matches_rejected_;
  if (r.odom_missing) ++odom_missing_;
  if (r.odom_jump) ++odom_jumps_;
  int node = scans_.empty() ? -1 : scans_.back().node;
  if (r.inserted) {
    node = pose_graph_.AddNode(scan.stamp_s, r.local_pose, std::move(r.matching_points), r.insertion, local_.submaps());
  }
  scans_.push_back({scan.stamp_s, r.local_pose, node});
  if (r.inserted) CheckTotalMemory();
}

void GraphSlam::CheckTotalMemory() const {
  const double mb = static_cast<double>(pose_graph_.GridMemoryBytes()) / 1048576.0;
  if (mb <= config_.submaps.max_total_memory_mb) return;
  std::ostringstream e;
  e << "graph SLAM: the " << pose_graph_.num_submaps() << " submaps' grids hold " << mb
    << " MB after the scan at t = " << last_stamp_s_ << " s, beyond submaps.max_total_memory_mb = "
    << config_.submaps.max_total_memory_mb
    << " MB; raise it, or use a coarser submaps.resolution_m";
  throw GridMemoryError(e.str());
}

void GraphSlam::Finish() { pose_graph_.Optimize(); }

Pose2 GraphSlam::GlobalPose(const ScanPose& s) const {
  if (s.node < 0) return pose_graph_.LocalToGlobal(s.local_pose);
  // Carry the scan with its node: global(node) ∘ local(node)⁻¹ ∘ local(scan).
  return pose_graph_.NodeGlobalPose(s.node) * Between(pose_graph_.NodeLocalPose(s.node), s.local_pose);
}

Pose2 GraphSlam::CurrentPose() const { return scans_.empty() ? Pose2{} : GlobalPose(scans_.back()); }

std::vector<StampedPose> GraphSlam::Trajectory() const {
  std::vector<StampedPose> out;
  out.reserve(scans_.size());
  for (const ScanPose& s : scans_) out.push_back({s.stamp_s, GlobalPose(s)});
  return out;
}

OccupancyGrid GraphSlam::Map() const { return pose_graph_.AssembleMap(config_.map_resolution_m); }

SlamStats GraphSlam::Stats() const {
  const PoseGraphCounters& c = pose_graph_.counters();
  SlamStats s;
  s.values = {{"scans_processed", static_cast<double>(scans_.size())},
              {"scans_skipped", static_cast<double>(scans_skipped_)},
              {"scans_matched", static_cast<double>(scans_matched_)},
              {"local_matches_rejected_low_score", static_cast<double>(local_matches_rejected_)},
              {"odom_missing", static_cast<double>(odom_missing_)},
              {"odom_jumps", static_cast<double>(odom_jumps_)},
              {"nodes", static_cast<double>(pose_graph_.num_nodes())},
              {"submaps", static_cast<double>(pose_graph_.num_submaps())},
              {"grid_memory_mb", static_cast<double>(pose_graph_.GridMemoryBytes()) / 1048576.0},
              {"loop_closure_searches", static_cast<double>(c.loop_closure_searches)},
              {"loop_closures_accepted", static_cast<double>(c.loop_closures_accepted)},
              {"loop_closures_rejected_low_score", static_cast<double>(c.loop_closures_rejected_low_score)},
              {"global_searches", static_cast<double>(c.global_searches)},
              {"global_closures_accepted", static_cast<double>(c.global_closures_accepted)},
              {"optimizations", static_cast<double>(c.optimizations)}};
  return s;
}

}  // namespace mwf::slam::graph

namespace mwf::slam {

std::unique_ptr<Slam> MakeGraphSlam(const graph::GraphSlamConfig& config) {
  return std::make_unique<graph::GraphSlam>(config);
}

}  // namespace mwf::slam
