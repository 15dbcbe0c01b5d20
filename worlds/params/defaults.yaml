# Every module's default parameters, in the sections of a scenario's `parameters:` (mwf run,
# --set SECTION.KEY=VALUE). GENERATED from the code, each module's ToYaml of its default config
# (bench/run/module_defaults.cpp): do not edit. After changing a default, regenerate it with
#   build/bench/cli/mwf defaults > worlds/params/defaults.yaml
# (tests/config/defaults_file_test.cpp fails while it differs).

perception:
  cluster_distance_m: 0.13
  min_cluster_points: 3
  min_confidence: 0.3
  model_path: ""  # "" = the shipped model chosen by the scanner's resolution (DefaultModelPath)
  min_cluster_range_m: 0.0
  max_cluster_range_m: 10.0
  max_cluster_width_m: 1.0

tracker:
  q: 0.05
  r: 0.1
  p0: 0.05
  reference_period_s: 0.025
  delta_m: 0.5
  motion: path_length
  motion_dead_band_m: 0.1
  weak_detections_continue: true
  weak_only_static_s: 1.0
  single_leg_min_confidence: 0.3
  single_leg_path_m: 0.5
  epsilon: 0.9
  c_min: 0.1
  confidence_alpha: 0.95
  gate_m: 0.35
  gate_speed_mps: 1.5
  max_pair_distance_m: 0.8
  person_coast_s: 0.8
  max_time_gap_s: 1.0
  expected_min_pair_s: 0.5
  grid:
    resolution_m: 0.1
    decay_time_s: 3.0
    occupied_time_s: 0.2
    radius_m: 15.0

filter:
  zeta_m: 0.35
  mode: people

follow:
  follow_distance: 1.0
  min_clearance_to_target: 0.6
  max_linear_speed: 1.3
  max_linear_accel: 1.0
  max_angular_speed: 4.0
  max_angular_accel: 2.0
  turn_slowdown: 1.2
  stale_timeout: 0.25
  search_speed: 0.4
  feedforward_fade: 0.25
  velocity_feedforward: 1.0
  linear_pid:
    kp: 0.9
    ki: 0.1
    kd: 0.15
    output_max: 1.3
    integral_limit: 0.1
  angular_pid:
    kp: 1.8
    ki: 0.0
    kd: 0.15
    output_max: 4.0
    integral_limit: 0.5
  target:
    selection: closest_in_front
    given_position: [0.0, 0.0]
    max_select_range: 4.0
    start_standing: true
    start_standing_after: 2.0
    select_settle: 1.0
    reacquire_gate: 0.8
    reacquire_gate_growth: 0.3
    reach_speed: 1.5
    reacquire_timeout: 4.0
  safety:
    stop_distance: 0.25
    slow_distance: 1.2
    lateral_margin: 0.1

rbpf:
  particles: 30
  proposal: gaussian
  proposal_step_m: 0.0
  proposal_step_rad: 0.0
  grid:
    resolution_m: 0.02
    hit_logodds: 0.85
    miss_logodds: -0.28333333
    clamp_logodds: 5.0
    occupied_logodds: 0.0
    max_memory_mb: 1024.0
    max_extent_m: 4000.0
  matcher:
    sigma: 0.05
    kernel_size: 1
    lstep: 0.05
    astep: 0.05
    iterations: 5
    lsigma: 0.075
    null_likelihood: -0.5
    free_check: true
    coarse_levels: 0
    coarse_point_spacing_m: 0.1
  motion:
    srr: 0.1
    srt: 0.2
    str: 0.1
    stt: 0.2
  ogain: 3.0
  lskip: 0
  match_point_spacing_m: 0.0
  minimum_score: 0.0
  motion_prior_weight: 0.0
  linear_update_m: 1.0
  angular_update_rad: 0.5
  temporal_update_s: -1.0
  resample_threshold: 0.5
  max_range_m: 80.0
  max_urange_m: 80.0
  odom_jump_m: 3.0
  odom_jump_rad: 2.0
  jump_sigma_xy_m: 0.5
  jump_sigma_theta_rad: 0.3
  missing_sigma_xy_m: 0.2
  missing_sigma_theta_rad: 0.1
  threads: 1
  seed: 1  # mwf run: the run's seed (--seed, else the scenario's) unless given

graph:
  preprocess:
    min_range_m: 0.1
    max_range_m: 30.0
    missing_data_ray_length_m: 0.0
    voxel_filter_size_m: 0.025
    adaptive_max_length_m: 0.5
    adaptive_min_num_points: 200
    adaptive_max_range_m: 50.0
  motion_filter:
    max_time_s: 5.0
    max_distance_m: 0.2
    max_angle_rad: 0.0174533
  submaps:
    resolution_m: 0.02
    coarse_resolution_m: 0.05
    num_range_data: 90
    hit_probability: 0.55
    miss_probability: 0.49
    min_probability: 0.1
    max_probability: 0.9
    max_extent_m: 2000.0
    max_grid_memory_mb: 512.0
    max_total_memory_mb: 4096.0
  real_time_matcher:
    enabled: true
    linear_search_window_m: 0.15
    angular_search_window_rad: 0.1
    translation_delta_cost_weight: 1.0
    rotation_delta_cost_weight: 1.0
  ceres_matcher:
    occupied_space_weight: 1.0
    translation_weight: 10.0
    rotation_weight: 40.0
    max_num_iterations: 20
    local_min_score: 0.35
  loop_closure:
    enabled: true
    linear_search_window_m: 7.0
    angular_search_window_rad: 0.5236
    branch_and_bound_depth: 7
    min_score: 0.55
    max_constraint_distance_m: 15.0
    sample_every_n: 3
    global_search_every_n_nodes: 50
    global_min_score: 0.6
    refine_occupied_space_weight: 20.0
    refine_translation_weight: 10.0
    refine_rotation_weight: 1.0
  optimization:
    optimize_every_n_nodes: 30
    max_num_iterations: 50
    intra_translation_weight: 50.0
    intra_rotation_weight: 100.0
    consecutive_translation_weight: 20.0
    consecutive_rotation_weight: 50.0
    loop_translation_weight: 20.0
    loop_rotation_weight: 50.0
    huber_scale: 1.0
  map_resolution_m: 0.02
  match_interval_s: 0.1
  odom_jump_m: 3.0
  odom_jump_rad: 2.0
