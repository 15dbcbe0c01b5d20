mwf_library(mwf_types SOURCES laser_scan.cpp beam_directions.cpp odometry_interpolation.cpp LIBS Eigen3::Eigen)
mwf_test(mwf_types_test SOURCES pose2_test.cpp laser_scan_test.cpp beam_directions_test.cpp rng_test.cpp odometry_interpolation_test.cpp LIBS mwf_types Threads::Threads)
