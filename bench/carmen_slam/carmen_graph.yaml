# Graph SLAM settings for the thinned CARMEN logs of shared/data (scans 0.5-1 m and seconds apart,
# 180-360 beams): 5 cm grids as the peers, every scan inserted, loosened scan-matcher priors (the
# odometry is poor), wider real-time window, and loop closures weighted strongly (σ 2 mm / 1 mrad
# inside the Huber loss). Use: mwf slam LOG --slam graph --slam-config bench/carmen_slam/carmen_graph.yaml.
# Measured ATE (shared/tools/ate.py on the seed-1 degraded logs): bench/RESULTS.md, "Real data"
# (bench/experiments/results.sh regenerates it).
map_resolution_m: 0.05
motion_filter:
  max_distance_m: 0.0
submaps:
  resolution_m: 0.05
  coarse_resolution_m: 0.05
  num_range_data: 30
real_time_matcher:
  linear_search_window_m: 0.3
  angular_search_window_rad: 0.2
ceres_matcher:
  translation_weight: 1.0
  rotation_weight: 1.0
optimization:
  loop_translation_weight: 500.0
  loop_rotation_weight: 1000.0
