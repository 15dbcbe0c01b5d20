#include "core/slam/graph/graph_slam_config.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace mwf::slam::graph {
namespace {

using config::InRange;
using config::MapReader;

void ReadPreprocess(MapReader r, PreprocessConfig& c) {
  r.Read("min_range_m", &c.min_range_m, InRange(0.0, 1e3));
  r.Read("max_range_m", &c.max_range_m, InRange(0.0, 1e3));
  r.Expect(c.max_range_m > c.min_range_m, "max_range_m", "a value greater than min_range_m");
  r.Read("missing_data_ray_length_m", &c.missing_data_ray_length_m, InRange(0.0, 1e3));
  r.Read("voxel_filter_size_m", &c.voxel_filter_size_m, InRange(0.0, 10.0));
  r.Read("adaptive_max_length_m", &c.adaptive_max_length_m, InRange(1e-3, 10.0));
  r.Read("adaptive_min_num_points", &c.adaptive_min_num_points, InRange(1, 100000));
  r.Read("adaptive_max_range_m", &c.adaptive_max_range_m, InRange(0.01, 1e3));
  r.Finish();
}

void ReadMotionFilter(MapReader r, MotionFilterConfig& c) {
  r.Read("max_time_s", &c.max_time_s, InRange(0.0, 1e6));
  r.Read("max_distance_m", &c.max_distance_m, InRange(0.0, 1e3));
  r.Read("max_angle_rad", &c.max_angle_rad, InRange(0.0, 2 * M_PI));
  r.Finish();
}

void ReadSubmaps(MapReader r, SubmapConfig& c) {
  r.Read("resolution_m", &c.resolution_m, InRange(1e-3, 1.0));
  r.Read("coarse_resolution_m", &c.coarse_resolution_m, InRange(1e-3, 2.0));
  r.Expect(c.coarse_resolution_m >= c.resolution_m, "coarse_resolution_m", "a value >= resolution_m");
  r.Read("num_range_data", &c.num_range_data, InRange(1, 100000));
  r.Read("hit_probability", &c.hit_probability, InRange(0.5001, 0.99));
  r.Read("miss_probability", &c.miss_probability, InRange(0.01, 0.4999));
  r.Read("min_probability", &c.min_probability, InRange(0.01, 0.49));
  r.Read("max_probability", &c.max_probability, InRange(0.51, 0.99));
  r.Read("max_extent_m", &c.max_extent_m, InRange(1.0, 1e5));
  r.Read("max_grid_memory_mb", &c.max_grid_memory_mb, InRange(1.0, 1e6));
  r.Read("max_total_memory_mb", &c.max_total_memory_mb, InRange(1.0, 1e7));
  r.Finish();
}

void ReadRealTime(MapReader r, RealTimeMatcherConfig& c) {
  r.Read("enabled", &c.enabled);
  r.Read("linear_search_window_m", &c.linear_search_window_m, InRange(0.0, 5.0));
  r.Read("angular_search_window_rad", &c.angular_search_window_rad, InRange(0.0, M_PI));
  r.Read("translation_delta_cost_weight", &c.translation_delta_cost_weight, InRange(0.0, 1e6));
  r.Read("rotation_delta_cost_weight", &c.rotation_delta_cost_weight, InRange(0.0, 1e6));
  r.Finish();
}

void ReadCeres(MapReader r, CeresMatcherConfig& c) {
  r.Read("occupied_space_weight", &c.occupied_space_weight, InRange(1e-6, 1e6));
  r.Read("translation_weight", &c.translation_weight, InRange(0.0, 1e6));
  r.Read("rotation_weight", &c.rotation_weight, InRange(0.0, 1e6));
  r.Read("max_num_iterations", &c.max_num_iterations, InRange(1, 1000));
  r.Read("local_min_score", &c.local_min_score, InRange(0.0, 1.0));
  r.Finish();
}

void ReadLoop(MapReader r, LoopClosureConfig& c) {
  r.Read("enabled", &c.enabled);
  r.Read("linear_search_window_m", &c.linear_search_window_m, InRange(0.0, 100.0));
  r.Read("angular_search_window_rad", &c.angular_search_window_rad, InRange(0.0, M_PI));
  r.Read("branch_and_bound_depth", &c.branch_and_bound_depth, InRange(1, 12));
  r.Read("min_score", &c.min_score, InRange(0.0, 1.0));
  r.Read("max_constraint_distance_m", &c.max_constraint_distance_m, InRange(0.0, 1e4));
  r.Read("sample_every_n", &c.sample_every_n, InRange(1, 100000));
  r.Read("global_search_every_n_nodes", &c.global_search_every_n_nodes, InRange(0, 1000000));
  r.Read("global_min_score", &c.global_min_score, InRange(0.0, 1.0));
  r.Read("refine_occupied_space_weight", &c.refine_occupied_space_weight, InRange(0.0, 1e9));
  r.Read("refine_translation_weight", &c.refine_translation_weight, InRange(0.0, 1e9));
  r.Read("refine_rotation_weight", &c.refine_rotation_weight, InRange(0.0, 1e9));
  r.Finish();
}

void ReadOptimization(MapReader r, OptimizationConfig& c) {
  r.Read("optimize_every_n_nodes", &c.optimize_every_n_nodes, InRange(0, 1000000));
  r.Read("max_num_iterations", &c.max_num_iterations, InRange(1, 10000));
  r.Read("intra_translation_weight", &c.intra_translation_weight, InRange(0.0, 1e9));
  r.Read("intra_rotation_weight", &c.intra_rotation_weight, InRange(0.0, 1e9));
  r.Read("consecutive_translation_weight", &c.consecutive_translation_weight, InRange(0.0, 1e9));
  r.Read("consecutive_rotation_weight", &c.consecutive_rotation_weight, InRange(0.0, 1e9));
  r.Read("loop_translation_weight", &c.loop_translation_weight, InRange(0.0, 1e9));
  r.Read("loop_rotation_weight", &c.loop_rotation_weight, InRange(0.0, 1e9));
  r.Read("huber_scale", &c.huber_scale, InRange(1e-9, 1e9));
  r.Finish();
}

}  // namespace

GraphSlamConfig LoadGraphSlamConfig(config::MapReader& r) {
  GraphSlamConfig c;
  ReadPreprocess(r.Child("preprocess"), c.preprocess);
  ReadMotionFilter(r.Child("motion_filter"), c.motion_filter);
  ReadSubmaps(r.Child("submaps"), c.submaps);
  ReadRealTime(r.Child("real_time_matcher"), c.real_time_matcher);
  ReadCeres(r.Child("ceres_matcher"), c.ceres_matcher);
  ReadLoop(r.Child("loop_closure"), c.loop_closure);
  ReadOptimization(r.Child("optimization"), c.optimization);
  r.Read("map_resolution_m", &c.map_resolution_m, InRange(1e-3, 1.0));
  r.Read("match_interval_s", &c.match_interval_s, InRange(0.0, 10.0));
  r.Read("odom_jump_m", &c.odom_jump_m, InRange(1e-3, 1e6));
  r.Read("odom_jump_rad", &c.odom_jump_rad, InRange(1e-3, 2 * M_PI));
  r.Finish();
  ValidateGraphSlamConfig(c);
  return c;
}

YAML::Node ToYaml(const GraphSlamConfig& c) {
  using config::NumberNode;
  YAML::Node n;
  {
    const PreprocessConfig& x = c.preprocess;
    YAML::Node s = n["preprocess"];
    s["min_range_m"] = NumberNode(x.min_range_m);
    s["max_range_m"] = NumberNode(x.max_range_m);
    s["missing_data_ray_length_m"] = NumberNode(x.missing_data_ray_length_m);
    s["voxel_filter_size_m"] = NumberNode(x.voxel_filter_size_m);
    s["adaptive_max_length_m"] = NumberNode(x.adaptive_max_length_m);
    s["adaptive_min_num_points"] = x.adaptive_min_num_points;
    s["adaptive_max_range_m"] = NumberNode(x.adaptive_max_range_m);
  }
  {
    const MotionFilterConfig& x = c.motion_filter;
    YAML::Node s = n["motion_filter"];
    s["max_time_s"] = NumberNode(x.max_time_s);
    s["max_distance_m"] = NumberNode(x.max_distance_m);
    s["max_angle_rad"] = NumberNode(x.max_angle_rad);
  }
  {
    const SubmapConfig& x = c.submaps;
    YAML::Node s = n["submaps"];
    s["resolution_m"] = NumberNode(x.resolution_m);
    s["coarse_resolution_m"] = NumberNode(x.coarse_resolution_m);
    s["num_range_data"] = x.num_range_data;
    s["hit_probability"] = NumberNode(x.hit_probability);
    s["miss_probability"] = NumberNode(x.miss_probability);
    s["min_probability"] = NumberNode(x.min_probability);
    s["max_probability"] = NumberNode(x.max_probability);
    s["max_extent_m"] = NumberNode(x.max_extent_m);
    s["max_grid_memory_mb"] = NumberNode(x.max_grid_memory_mb);
    s["max_total_memory_mb"] = NumberNode(x.max_total_memory_mb);
  }
  {
    const RealTimeMatcherConfig& x = c.real_time_matcher;
    YAML::Node s = n["real_time_matcher"];
    s["enabled"] = x.enabled;
    s["linear_search_window_m"] = NumberNode(x.linear_search_window_m);
    s["angular_search_window_rad"] = NumberNode(x.angular_search_window_rad);
    s["translation_delta_cost_weight"] = NumberNode(x.translation_delta_cost_weight);
    s["rotation_delta_cost_weight"] = NumberNode(x.rotation_delta_cost_weight);
  }
  {
    const CeresMatcherConfig& x = c.ceres_matcher;
    YAML::Node s = n["ceres_matcher"];
    s["occupied_space_weight"] = NumberNode(x.occupied_space_weight);
    s["translation_weight"] = NumberNode(x.translation_weight);
    s["rotation_weight"] = NumberNode(x.rotation_weight);
    s["max_num_iterations"] = x.max_num_iterations;
    s["local_min_score"] = NumberNode(x.local_min_score);
  }
  {
    const LoopClosureConfig& x = c.loop_closure;
    YAML::Node s = n["loop_closure"];
    s["enabled"] = x.enabled;
    s["linear_search_window_m"] = NumberNode(x.linear_search_window_m);
    s["angular_search_window_rad"] = NumberNode(x.angular_search_window_rad);
    s["branch_and_bound_depth"] = x.branch_and_bound_depth;
    s["min_score"] = NumberNode(x.min_score);
    s["max_constraint_distance_m"] = NumberNode(x.max_constraint_distance_m);
    s["sample_every_n"] = x.sample_every_n;
    s["global_search_every_n_nodes"] = x.global_search_every_n_nodes;
    s["global_min_score"] = NumberNode(x.global_min_score);
    s["refine_occupied_space_weight"] = NumberNode(x.refine_occupied_space_weight);
    s["refine_translation_weight"] = NumberNode(x.refine_translation_weight);
    s["refine_rotation_weight"] = NumberNode(x.refine_rotation_weight);
  }
  {
    const OptimizationConfig& x = c.optimization;
    YAML::Node s = n["optimization"];
    s["optimize_every_n_nodes"] = x.optimize_every_n_nodes;
    s["max_num_iterations"] = x.max_num_iterations;
    s["intra_translation_weight"] = NumberNode(x.intra_translation_weight);
    s["intra_rotation_weight"] = NumberNode(x.intra_rotation_weight);
    s["consecutive_translation_weight"] = NumberNode(x.consecutive_translation_weight);
    s["consecutive_rotation_weight"] = NumberNode(x.consecutive_rotation_weight);
    s["loop_translation_weight"] = NumberNode(x.loop_translation_weight);
    s["loop_rotation_weight"] = NumberNode(x.loop_rotation_weight);
    s["huber_scale"] = NumberNode(x.huber_scale);
  }
  n["map_resolution_m"] = NumberNode(c.map_resolution_m);
  n["match_interval_s"] = NumberNode(c.match_interval_s);
  n["odom_jump_m"] = NumberNode(c.odom_jump_m);
  n["odom_jump_rad"] = NumberNode(c.odom_jump_rad);
  return n;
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
