mwf_library(mwf_sim_robot SOURCES robot_config.cpp velocity_limiter.cpp robot.cpp LIBS mwf_sim_physics mwf_config)
mwf_test(mwf_sim_robot_test SOURCES robot_test.cpp LIBS mwf_sim_robot)
