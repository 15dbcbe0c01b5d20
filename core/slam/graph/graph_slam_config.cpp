#include "core/slam/graph/graph_slam_config.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace mwf::slam::graph {
namespace {

using config::MapReader;

// Reads `key` when present and checks lo <= value <= hi (inclusive).
template <class T>
void Read(MapReader& r, const std::string& key, T& value, T lo, T hi) {
  r.Optional(key, value);
  r.Expect(std::isfinite(static_cast<double>(value)) && value >= lo && value <= hi, key,
           "a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void ReadPreprocess(MapReader r, PreprocessConfig& c) {
  Read(r, "min_range_m", c.min_range_m, 0.0, 1e3);
  Read(r, "max_range_m", c.max_range_m, 0.0, 1e3);
  r.Expect(c.max_range_m > c.min_range_m, "max_range_m", "a value greater than min_range_m");
  Read(r, "missing_data_ray_length_m", c.missing_data_ray_length_m, 0.0, 1e3);
  Read(r, "voxel_filter_size_m", c.voxel_filter_size_m, 0.0, 10.0);
  Read(r, "adaptive_max_length_m", c.adaptive_max_length_m, 1e-3, 10.0);
  Read(r, "adaptive_min_num_points", c.adaptive_min_num_points, 1, 100000);
  Read(r, "adaptive_max_range_m", c.adaptive_max_range_m, 0.01, 1e3);
  r.Finish();
}

void ReadMotionFilter(MapReader r, MotionFilterConfig& c) {
  Read(r, "max_time_s", c.max_time_s, 0.0, 1e6);
  Read(r, "max_distance_m", c.max_distance_m, 0.0, 1e3);
  Read(r, "max_angle_rad", c.max_angle_rad, 0.0, 2 * M_PI);
  r.Finish();
}

void ReadSubmaps(MapReader r, SubmapConfig& c) {
  Read(r, "resolution_m", c.resolution_m, 1e-3, 1.0);
  Read(r, "coarse_resolution_m", c.coarse_resolution_m, 1e-3, 2.0);
  r.Expect(c.coarse_resolution_m >= c.resolution_m, "coarse_resolution_m", "a value >= resolution_m");
  Read(r, "num_range_data", c.num_range_data, 1, 100000);
  Read(r, "hit_probability", c.hit_probability, 0.5001, 0.99);
  Read(r, "miss_probability", c.miss_probability, 0.01, 0.4999);
  Read(r, "min_probability", c.min_probability, 0.01, 0.49);
  Read(r, "max_probability", c.max_probability, 0.51, 0.99);
  Read(r, "max_extent_m", c.max_extent_m, 1.0, 1e5);
  Read(r, "max_grid_memory_mb", c.max_grid_memory_mb, 1.0, 1e6);
  Read(r, "max_total_memory_mb", c.max_total_memory_mb, 1.0, 1e7);
  r.Finish();
}

void ReadRealTime(MapReader r, RealTimeMatcherConfig& c) {
  r.Optional("enabled", c.enabled);
  Read(r, "linear_search_window_m", c.linear_search_window_m, 0.0, 5.0);
  Read(r, "angular_search_window_rad", c.angular_search_window_rad, 0.0, M_PI);
  Read(r, "translation_delta_cost_weight", c.translation_delta_cost_weight, 0.0, 1e6);
  Read(r, "rotation_delta_cost_weight", c.rotation_delta_cost_weight, 0.0, 1e6);
  r.Finish();
}

void ReadCeres(MapReader r, CeresMatcherConfig& c) {
  Read(r, "occupied_space_weight", c.occupied_space_weight, 1e-6, 1e6);
  Read(r, "translation_weight", c.translation_weight, 0.0, 1e6);
  Read(r, "rotation_weight", c.rotation_weight, 0.0, 1e6);
  Read(r, "max_num_iterations", c.max_num_iterations, 1, 1000);
  Read(r, "local_min_score", c.local_min_score, 0.0, 1.0);
  r.Finish();
}

void ReadLoop(MapReader r, LoopClosureConfig& c) {
  r.Optional("enabled", c.enabled);
  Read(r, "linear_search_window_m", c.linear_search_window_m, 0.0, 100.0);
  Read(r, "angular_search_window_rad", c.angular_search_window_rad, 0.0, M_PI);
  Read(r, "branch_and_bound_depth", c.branch_and_bound_depth, 1, 12);
  Read(r, "min_score", c.min_score, 0.0, 1.0);
  Read(r, "max_constraint_distance_m", c.max_constraint_distance_m, 0.0, 1e4);
  Read(r, "sample_every_n", c.sample_every_n, 1, 100000);
  Read(r, "global_search_every_n_nodes", c.global_search_every_n_nodes, 0, 1000000);
  Read(r, "global_min_score", c.global_min_score, 0.0, 1.0);
  Read(r, "refine_occupied_space_weight", c.refine_occupied_space_weight, 0.0, 1e9);
  Read(r, "refine_translation_weight", c.refine_translation_weight, 0.0, 1e9);
  Read(r, "refine_rotation_weight", c.refine_rotation_weight, 0.0, 1e9);
  r.Finish();
}

void ReadOptimization(MapReader r, OptimizationConfig& c) {
  Read(r, "optimize_every_n_nodes", c.optimize_every_n_nodes, 0, 1000000);
  Read(r, "max_num_iterations", c.max_num_iterations, 1, 10000);
  Read(r, "intra_translation_weight", c.intra_translation_weight, 0.0, 1e9);
  Read(r, "intra_rotation_weight", c.intra_rotation_weight, 0.0, 1e9);
  Read(r, "consecutive_translation_weight", c.consecutive_translation_weight, 0.0, 1e9);
  Read(r, "consecutive_rotation_weight", c.consecutive_rotation_weight, 0.0, 1e9);
  Read(r, "loop_translation_weight", c.loop_translation_weight, 0.0, 1e9);
  Read(r, "loop_rotation_weight", c.loop_rotation_weight, 0.0, 1e9);
  Read(r, "huber_scale", c.huber_scale, 1e-9, 1e9);
  r.Finish();
}

}  // namespace

GraphSlamConfig LoadGraphSlamConfig(config::MapReader& r) {
  GraphSlamConfig c;
  if (r.Has("laser_in_base")) {
    std::vector<double> v;
    r.Optional("laser_in_base", v);
    r.Expect(v.size() == 3 && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]), "laser_in_base",
             "[x, y, theta] (three numbers)");
    c.laser_in_base = {v[0], v[1], v[2]};
  }
  ReadPreprocess(r.Child("preprocess"), c.preprocess);
  ReadMotionFilter(r.Child("motion_filter"), c.motion_filter);
  ReadSubmaps(r.Child("submaps"), c.submaps);
  ReadRealTime(r.Child("real_time_matcher"), c.real_time_matcher);
  ReadCeres(r.Child("ceres_matcher"), c.ceres_matcher);
  ReadLoop(r.Child("loop_closure"), c.loop_closure);
  ReadOptimization(r.Child("optimization"), c.optimization);
  Read(r, "map_resolution_m", c.map_resolution_m, 1e-3, 1.0);
  Read(r, "match_interval_s", c.match_interval_s, 0.0, 10.0);
  Read(r, "odom_jump_m", c.odom_jump_m, 1e-3, 1e6);
  Read(r, "odom_jump_rad", c.odom_jump_rad, 1e-3, 2 * M_PI);
  r.Finish();
  ValidateGraphSlamConfig(c);
  return c;
}

void ValidateGraphSlamConfig(const GraphSlamConfig& c) {
  auto check = [](bool ok, const char* what) {
    if (!ok) throw config::ConfigError(std::string("graph SLAM config: ") + what);
  };
  // lo <= value <= hi (false for NaN), else an error naming the key and the value.
  auto range = [](double value, double lo, double hi, const char* key) {
    if (value >= lo && value <= hi) return;
    std::ostringstream e;
    e << "graph SLAM config: " << key << " = " << value << ", expected a value in [" << lo << ", " << hi << "]";
    throw config::ConfigError(e.str());
  };
  const Pose2& mount = c.laser_in_base;
  if (!std::isfinite(mount.x) || !std::isfinite(mount.y) || !std::isfinite(mount.theta)) {
    std::ostringstream e;
    e << "graph SLAM config: laser_in_base = [" << mount.x << ", " << mount.y << ", " << mount.theta
      << "], expected three finite numbers [x, y, theta]";
    throw config::ConfigError(e.str());
  }
  check(c.preprocess.max_range_m > c.preprocess.min_range_m, "preprocess.max_range_m must exceed min_range_m");
  check(c.preprocess.adaptive_min_num_points >= 1, "preprocess.adaptive_min_num_points must be >= 1");
  check(c.preprocess.adaptive_max_length_m > 0, "preprocess.adaptive_max_length_m must be > 0");
  range(c.submaps.resolution_m, 1e-3, 1.0, "submaps.resolution_m");
  range(c.submaps.coarse_resolution_m, c.submaps.resolution_m, 2.0, "submaps.coarse_resolution_m");
  range(c.submaps.max_extent_m, 1.0, 1e5, "submaps.max_extent_m");
  range(c.submaps.max_grid_memory_mb, 1.0, 1e6, "submaps.max_grid_memory_mb");
  range(c.submaps.max_total_memory_mb, 1.0, 1e7, "submaps.max_total_memory_mb");
  check(c.submaps.num_range_data >= 1, "submaps.num_range_data must be >= 1");
  check(c.submaps.hit_probability > 0.5 && c.submaps.hit_probability < 1, "submaps.hit_probability in (0.5, 1)");
  check(c.submaps.miss_probability > 0 && c.submaps.miss_probability < 0.5, "submaps.miss_probability in (0, 0.5)");
  check(c.submaps.min_probability > 0 && c.submaps.min_probability < 0.5 && c.submaps.max_probability > 0.5 &&
            c.submaps.max_probability < 1,
        "submaps: 0 < min_probability < 0.5 < max_probability < 1");
  check(c.loop_closure.branch_and_bound_depth >= 1, "loop_closure.branch_and_bound_depth must be >= 1");
  check(c.loop_closure.sample_every_n >= 1, "loop_closure.sample_every_n must be >= 1");
  check(c.ceres_matcher.max_num_iterations >= 1 && c.optimization.max_num_iterations >= 1,
        "max_num_iterations must be >= 1");
  range(c.map_resolution_m, 1e-3, 1.0, "map_resolution_m");
  range(c.odom_jump_m, 1e-3, 1e6, "odom_jump_m");
  range(c.odom_jump_rad, 1e-3, 2 * M_PI, "odom_jump_rad");
}

}  // namespace mwf::slam::graph
