# Graph SLAM settings for the thinned CARMEN logs (scans 0.5-1 m and seconds apart, 180 beams).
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
