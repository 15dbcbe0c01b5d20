#include "core/slam/graph/pose_graph.hpp"

#include <algorithm>
#include <cmath>

#include "core/slam/graph/scan_matching.hpp"

namespace mwf::slam::graph {

PoseGraph::PoseGraph(const GraphSlamConfig& config) : config_(config) {}

bool PoseGraph::NodeInSubmap(int node, int submap) const {
  const std::vector<int>& s = nodes_[node].submaps;
  return std::find(s.begin(), s.end(), submap) != s.end();
}

int PoseGraph::num_loop_constraints() const {
  return static_cast<int>(std::count_if(constraints_.begin(), constraints_.end(), [](const Constraint& c) { return c.loop; }));
}

int PoseGraph::AddNode(double stamp_s, const Pose2& local_pose, PointCloud points,
                       const ActiveSubmaps::InsertResult& insertion,
                       const std::vector<std::shared_ptr<Submap>>& submaps) {
  for (const int index : insertion.inserted) {
    while (static_cast<int>(submaps_.size()) <= index) {
      const auto& s = submaps[submaps_.size()];
      SubmapEntry e;
      e.submap = s;
      e.global_pose = global_from_local_ * s->local_pose;
      submaps_.push_back(std::move(e));
    }
  }
  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({stamp_s, local_pose, global_from_local_ * local_pose, std::move(points), insertion.inserted});
  for (const int index : insertion.inserted) {
    constraints_.push_back({index, node, Between(submaps_[index].submap->local_pose, local_pose), false});
  }
  if (config_.loop_closure.enabled) {
    if (insertion.finished >= 0) FinishSubmap(insertion.finished);
    for (int s = 0; s < num_submaps(); ++s) {
      if (submaps_[s].finished && !NodeInSubmap(node, s)) TryLoopClosure(node, s, false);
    }
    const int every = config_.loop_closure.global_search_every_n_nodes;
    if (every > 0 && node > 0 && node % every == 0) {
      // Whole-submap search against the finished submaps in turn.
      for (int tries = 0; tries < num_submaps(); ++tries) {
        const int s = global_search_cursor_++ % num_submaps();
        if (submaps_[s].finished && !NodeInSubmap(node, s)) {
          TryLoopClosure(node, s, true);
          break;
        }
      }
    }
  } else if (insertion.finished >= 0) {
    submaps_[insertion.finished].finished = true;
  }
  ++nodes_since_optimization_;
  const int n = config_.optimization.optimize_every_n_nodes;
  if (n > 0 && nodes_since_optimization_ >= n) Optimize();
  return node;
}

std::size_t PoseGraph::GridMemoryBytes() const {
  std::size_t n = 0;
  for (const SubmapEntry& e : submaps_) {
    n += e.submap->fine.MemoryBytes() + e.submap->coarse.MemoryBytes();
    if (e.stack) n += e.stack->MemoryBytes();
  }
  return n;
}

void PoseGraph::FinishSubmap(int submap) {
  SubmapEntry& e = submaps_[submap];
  e.finished = true;
  e.stack = std::make_unique<PrecomputationGridStack>(e.submap->coarse, config_.loop_closure.branch_and_bound_depth);
  // Earlier nodes can now close loops against it.
  for (int node = 0; node + 1 < num_nodes(); ++node) {
    if (!NodeInSubmap(node, submap)) TryLoopClosure(node, submap, false);
  }
}

void PoseGraph::TryLoopClosure(int node, int submap, bool global_search) {
  SubmapEntry& e = submaps_[submap];
  const Node& n = nodes_[node];
  const LoopClosureConfig& lc = config_.loop_closure;
  Pose2 initial = Between(e.global_pose, n.global_pose);
  if (!global_search) {
    if (std::hypot(initial.x, initial.y) > lc.max_constraint_distance_m) return;
    if (e.sample_counter++ % lc.sample_every_n != 0) return;
  }
  if (!e.stack || e.submap->coarse.width() == 0) return;
  SearchWindow window{lc.linear_search_window_m, lc.angular_search_window_rad};
  double min_score = lc.min_score;
  if (global_search) {
    ++counters_.global_searches;
    const ProbabilityGrid& g = e.submap->coarse;
    const Eigen::Vector2d centre = g.origin() + 0.5 * g.resolution() * Eigen::Vector2d(g.width(), g.height());
    initial = {centre.x(), centre.y(), initial.theta};
    window = {0.5 * g.resolution() * std::hypot(g.width(), g.height()), M_PI};
    min_score = lc.global_min_score;
  } else {
    ++counters_.loop_closure_searches;
  }
  const std::optional<MatchResult> match = BranchAndBoundMatch(*e.stack, n.points, initial, window, min_score);
  if (!match) {
    ++counters_.loop_closures_rejected_low_score;
    return;
  }
  // Refine on the coarse then the fine grid, lightly tied to the branch-and-bound pose.
  CeresMatcherConfig refine = config_.ceres_matcher;
  refine.occupied_space_weight = config_.loop_closure.refine_occupied_space_weight;
  refine.translation_weight = config_.loop_closure.refine_translation_weight;
  refine.rotation_weight = config_.loop_closure.refine_rotation_weight;
  Pose2 pose = CeresMatch(e.submap->coarse, n.points, match->pose, match->pose, refine);
  pose = CeresMatch(e.submap->fine, n.points, pose, pose, refine);
  constraints_.push_back({submap, node, pose, true});
  ++counters_.loop_closures_accepted;
  if (global_search) ++counters_.global_closures_accepted;
}

void PoseGraph::Optimize() {
  nodes_since_optimization_ = 0;
  if (nodes_.empty()) return;
  const int s = num_submaps();
  const OptimizationConfig& o = config_.optimization;
  std::vector<Pose2> poses;
  poses.reserve(submaps_.size() + nodes_.size());
  for (const SubmapEntry& e : submaps_) poses.push_back(e.global_pose);
  for (const Node& n : nodes_) poses.push_back(n.global_pose);
  std::vector<PoseConstraint> constraints;
  for (const Constraint& c : constraints_) {
    constraints.push_back({c.submap, s + c.node, c.relative,
                           c.loop ? o.loop_translation_weight : o.intra_translation_weight,
                           c.loop ? o.loop_rotation_weight : o.intra_rotation_weight, c.loop});
  }
  for (int i = 0; i + 1 < num_nodes(); ++i) {
    constraints.push_back({s + i, s + i + 1, Between(nodes_[i].local_pose, nodes_[i + 1].local_pose),
                           o.consecutive_translation_weight, o.consecutive_rotation_weight, false});
  }
  OptimizePoses(poses, constraints, 0, o.max_num_iterations, o.huber_scale);
  for (int i = 0; i < s; ++i) submaps_[i].global_pose = poses[i];
  for (int i = 0; i < num_nodes(); ++i) nodes_[i].global_pose = poses[s + i];
  const Node& last = nodes_.back();
  global_from_local_ = last.global_pose * last.local_pose.Inverse();
  ++counters_.optimizations;
}

OccupancyGrid PoseGraph::AssembleMap(double res) const {
  // Bounds of all submaps in the global frame.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const SubmapEntry& e : submaps_) {
    const ProbabilityGrid& g = e.submap->fine;
    if (g.width() == 0) continue;
    for (int cx = 0; cx < 2; ++cx) {
      for (int cy = 0; cy < 2; ++cy) {
        const Eigen::Vector2d corner = g.origin() + g.resolution() * Eigen::Vector2d(cx * g.width(), cy * g.height());
        const Eigen::Vector2d p = e.global_pose.Transform(corner);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
  }
  if (lo.x() > hi.x()) return OccupancyGrid(res, Pose2{}, 0, 0);
  const Eigen::Vector2d origin(std::floor(lo.x() / res) * res, std::floor(lo.y() / res) * res);
  const int w = static_cast<int>(std::ceil((hi.x() - origin.x()) / res)) + 1;
  const int h = static_cast<int>(std::ceil((hi.y() - origin.y()) / res)) + 1;
  OccupancyGrid map(res, Pose2{origin.x(), origin.y(), 0.0}, w, h);
  std::vector<float> log_odds(static_cast<std::size_t>(w) * h, 0.0f);
  std::vector<std::uint8_t> seen(log_odds.size(), 0);
  for (const SubmapEntry& e : submaps_) {
    const ProbabilityGrid& g = e.submap->fine;
    if (g.width() == 0) continue;
    std::vector<float> cell_log_odds(ProbabilityGrid::kMaxValue + 1);
    for (int v = 1; v <= ProbabilityGrid::kMaxValue; ++v) {
      const double p = g.ValueToProbability(static_cast<std::uint16_t>(v));
      cell_log_odds[v] = static_cast<float>(std::log(p / (1.0 - p)));
    }
    Eigen::Vector2d blo(1e300, 1e300), bhi(-1e300, -1e300);
    for (int cx = 0; cx < 2; ++cx) {
      for (int cy = 0; cy < 2; ++cy) {
        const Eigen::Vector2d p = e.global_pose.Transform(
            g.origin() + g.resolution() * Eigen::Vector2d(cx * g.width(), cy * g.height()));
        blo = blo.cwiseMin(p);
        bhi = bhi.cwiseMax(p);
      }
    }
    const int x0 = std::max(0, static_cast<int>(std::floor((blo.x() - origin.x()) / res)));
    const int y0 = std::max(0, static_cast<int>(std::floor((blo.y() - origin.y()) / res)));
    const int x1 = std::min(w - 1, static_cast<int>(std::ceil((bhi.x() - origin.x()) / res)));
    const int y1 = std::min(h - 1, static_cast<int>(std::ceil((bhi.y() - origin.y()) / res)));
    const Pose2 inv = e.global_pose.Inverse();
    const double c = std::cos(inv.theta), s = std::sin(inv.theta);
    const double inv_res = 1.0 / g.resolution();
    for (int iy = y0; iy <= y1; ++iy) {
      const Eigen::Vector2d row_start = inv.Transform(map.CellCenter(x0, iy));
      for (int ix = x0; ix <= x1; ++ix) {
        const double qx = row_start.x() + (ix - x0) * res * c, qy = row_start.y() + (ix - x0) * res * s;
        const int gx = static_cast<int>(std::floor((qx - g.origin().x()) * inv_res));
        const int gy = static_cast<int>(std::floor((qy - g.origin().y()) * inv_res));
        const std::uint16_t v = g.Value(gx, gy);
        if (v == ProbabilityGrid::kUnknown) continue;
        const std::size_t k = static_cast<std::size_t>(iy) * w + ix;
        log_odds[k] += cell_log_odds[v];
        seen[k] = 1;
      }
    }
  }
  for (std::size_t k = 0; k < log_odds.size(); ++k) {
    if (seen[k]) map.cells[k] = static_cast<float>(1.0 / (1.0 + std::exp(-static_cast<double>(log_odds[k]))));
  }
  return map;
}

}  // namespace mwf::slam::graph
