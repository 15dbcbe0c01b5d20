// Configuration of the Cartographer-class "graph" SLAM back end (Hess, Kohler, Rapp, Andor 2016,
// "Real-time loop closure in 2D LIDAR SLAM"). Defaults follow Cartographer's 2D defaults where they
// apply; the map resolution is the paper's 0.02 m (mapping_while_following.tex, Sec. IV).
#pragma once

#include "core/config/yaml_reader.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::graph {

// Scan preprocessing (Hess et al. Sec. IV-A; Cartographer's voxel and adaptive voxel filters).
struct PreprocessConfig {
  double min_range_m = 0.1;                // returns closer than this are dropped
  double max_range_m = 30.0;               // returns farther than this become misses (if enabled)
  double missing_data_ray_length_m = 0.0;  // free-space ray for no-returns; 0 = none (people-filtered
                                           // beams are no-returns: clearing through them could erase walls)
  double voxel_filter_size_m = 0.025;      // voxel edge for the points inserted into submaps
  double adaptive_max_length_m = 0.5;      // largest voxel of the adaptive filter (matching points)
  int adaptive_min_num_points = 200;       // the adaptive filter keeps at least this many points
  double adaptive_max_range_m = 50.0;      // points beyond this are not used for matching
  bool operator==(const PreprocessConfig&) const = default;
};

// Motion filter: a scan is inserted only after this much motion or time since the last insertion.
struct MotionFilterConfig {
  double max_time_s = 5.0;
  double max_distance_m = 0.2;
  double max_angle_rad = 0.0174533;  // 1 degree
  bool operator==(const MotionFilterConfig&) const = default;
};

// Submaps: probability grids built from a fixed number of range data, two active at a time.
struct SubmapConfig {
  double resolution_m = 0.02;         // fine grid: Ceres refinement and the exported map
  double coarse_resolution_m = 0.05;  // coarse grid: correlative and branch-and-bound matching
  int num_range_data = 90;            // range data per submap (the older active one is finished then)
  double hit_probability = 0.55;
  double miss_probability = 0.49;
  double min_probability = 0.1;  // cell probabilities are clamped to [min, max]
  double max_probability = 0.9;
  // Bounds on one submap grid (fine or coarse); growing past either throws GridMemoryError naming
  // the key, instead of allocating for an implausible pose or range.
  double max_extent_m = 2000.0;        // side of the grid's bounding box
  double max_grid_memory_mb = 512.0;   // its cells (2 bytes each): ~320 m square at 0.02 m
  // Bound on all submaps together: their fine and coarse grids and the loop-closure grids of the
  // finished ones (GraphSlam::AddScan throws GridMemoryError naming the key once they pass it).
  double max_total_memory_mb = 4096.0;
  bool operator==(const SubmapConfig&) const = default;
};

// Real-time correlative scan matcher (Olson 2009; Hess et al. Sec. IV-B), run before Ceres.
struct RealTimeMatcherConfig {
  bool enabled = true;
  double linear_search_window_m = 0.15;     // per-scan odometry error at 40 Hz is far smaller
  double angular_search_window_rad = 0.1;   // ~6 degrees
  double translation_delta_cost_weight = 1.0;  // score *= exp(-(w_t·|t| + w_r·|θ|)²)
  double rotation_delta_cost_weight = 1.0;
  bool operator==(const RealTimeMatcherConfig&) const = default;
};

// Ceres scan matcher against the submap (Hess et al. Sec. IV-C, eq. (CS)).
struct CeresMatcherConfig {
  double occupied_space_weight = 1.0;
  double translation_weight = 10.0;  // regularisation toward the predicted pose
  double rotation_weight = 40.0;
  int max_num_iterations = 20;
  double local_min_score = 0.35;  // below: the match is rejected, the odometry prediction is kept
  bool operator==(const CeresMatcherConfig&) const = default;
};

// Loop closure: branch-and-bound correlative matching against finished submaps (Hess et al. Sec. V-B/C).
struct LoopClosureConfig {
  bool enabled = true;
  double linear_search_window_m = 7.0;
  double angular_search_window_rad = 0.5236;  // 30 degrees
  int branch_and_bound_depth = 7;
  double min_score = 0.55;
  double max_constraint_distance_m = 15.0;  // node-to-submap distance (current estimate) to try
  int sample_every_n = 3;                   // try every n-th (node, submap) candidate pair
  int global_search_every_n_nodes = 50;     // whole-submap, full-turn search (0 = never)
  double global_min_score = 0.6;
  // Ceres refinement of a branch-and-bound match (coarse then fine grid), lightly tied to its pose.
  double refine_occupied_space_weight = 20.0;
  double refine_translation_weight = 10.0;
  double refine_rotation_weight = 1.0;
  bool operator==(const LoopClosureConfig&) const = default;
};

// Sparse pose graph optimisation (Hess et al. Sec. V-A, SPA). Weights are 1/σ of each residual.
struct OptimizationConfig {
  int optimize_every_n_nodes = 30;  // 0 = only in Finish()
  int max_num_iterations = 50;
  double intra_translation_weight = 50.0;  // node in submap, from local SLAM
  double intra_rotation_weight = 100.0;
  double consecutive_translation_weight = 20.0;  // consecutive nodes, from local SLAM
  double consecutive_rotation_weight = 50.0;
  double loop_translation_weight = 20.0;  // loop closures (Huber loss)
  double loop_rotation_weight = 50.0;
  double huber_scale = 1.0;
  bool operator==(const OptimizationConfig&) const = default;
};

struct GraphSlamConfig {
  Pose2 laser_in_base;  // pose of the laser frame on the base (set by slam::MakeSlam)
  PreprocessConfig preprocess;
  MotionFilterConfig motion_filter;
  SubmapConfig submaps;
  RealTimeMatcherConfig real_time_matcher;
  CeresMatcherConfig ceres_matcher;
  LoopClosureConfig loop_closure;
  OptimizationConfig optimization;
  double map_resolution_m = 0.02;  // resolution of Map()
  // Local SLAM matches a scan (and may insert it) at most this often; scans in between are placed by
  // the odometry increment from the last matched one. Matching every 40 Hz scan costs 4x the time,
  // and in a featureless corridor each match adds a small slide along it, so fewer matches drift less.
  double match_interval_s = 0.1;
  // Bad odometry (as RbpfConfig's): a step between two scans longer than odom_jump_m or turning more
  // than odom_jump_rad is a jump; it and missing (non-finite) odometry are replaced by zero motion
  // and the scan is matched at once, so the scan matcher alone places it.
  double odom_jump_m = 3.0;
  double odom_jump_rad = 2.0;
  bool operator==(const GraphSlamConfig&) const = default;
};

// Reads a GraphSlamConfig from a mapping (keys as the struct fields, nested mappings `preprocess`,
// `motion_filter`, `submaps`, `real_time_matcher`, `ceres_matcher`, `loop_closure`, `optimization`;
// not laser_in_base, which is the run's: slam::MakeSlam sets it), starting from the defaults; throws ConfigError on bad values.
GraphSlamConfig LoadGraphSlamConfig(config::MapReader& reader);
// The mapping LoadGraphSlamConfig reads, every key written: LoadGraphSlamConfig(ToYaml(c)) == c.
YAML::Node ToYaml(const GraphSlamConfig& c);

// Throws ConfigError (without a file position) naming the key, its value and the allowed range when
// a value is out of it. The one check of a final config: LoadGraphSlamConfig, the command line's
// overrides (--resolution, --laser-pose) and the GraphSlam constructor all call it.
void ValidateGraphSlamConfig(const GraphSlamConfig& config);

}  // namespace mwf::slam::graph
