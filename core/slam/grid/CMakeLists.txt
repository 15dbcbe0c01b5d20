# Log-odds occupancy grid with copy-on-write tiles and ray casting, shared by the SLAM back ends.
mwf_library(mwf_slam_grid SOURCES tiled_grid.cpp LIBS mwf_types Eigen3::Eigen)
mwf_test(mwf_slam_grid_test LABEL unit SOURCES tiled_grid_test.cpp LIBS mwf_slam_grid)
