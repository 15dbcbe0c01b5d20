# Cartographer-class graph SLAM back end (issue 5).
mwf_library(mwf_slam_graph
  SOURCES graph_slam_config.cpp range_data.cpp probability_grid.cpp submap.cpp scan_matching.cpp
          branch_and_bound.cpp pose_graph_optimizer.cpp local_trajectory_builder.cpp laser_odometry.cpp pose_graph.cpp
          graph_slam.cpp
  LIBS mwf_types mwf_config Ceres::ceres)
mwf_test(mwf_slam_graph_test LABEL unit
  SOURCES range_data_test.cpp submap_test.cpp scan_matching_test.cpp branch_and_bound_test.cpp
          pose_graph_optimizer_test.cpp graph_slam_config_test.cpp graph_slam_test.cpp
  LIBS mwf_slam_graph mwf_eval)
mwf_test(mwf_slam_graph_data_test LABEL data SOURCES graph_slam_data_test.cpp LIBS mwf_slam_graph mwf_carmen mwf_eval)
