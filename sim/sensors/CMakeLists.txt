mwf_library(mwf_sim_sensors SOURCES laser_config.cpp laser_model.cpp wheel_odometry.cpp
            LIBS mwf_sim_physics mwf_config mwf_types)
mwf_test(mwf_sim_sensors_test SOURCES laser_model_test.cpp wheel_odometry_test.cpp LIBS mwf_sim_sensors)
