# mwf_sim_record: observers writing a simulation to a ROS bag, CARMEN logs and path records.
mwf_library(mwf_sim_record SOURCES recorders.cpp LIBS mwf_sim mwf_ros_msgs mwf_carmen mwf_pipeline)
mwf_test(mwf_sim_record_test SOURCES recorders_test.cpp LIBS mwf_sim_record)
