# Recordings as Runner sources: ROS bags (scans, odometry, the /tf mount) and CARMEN logs.
mwf_library(mwf_recordings SOURCES bag_recording.cpp carmen_recording.cpp
            LIBS mwf_runner mwf_ros_msgs mwf_rosbag mwf_carmen mwf_types)
mwf_test(mwf_recordings_test SOURCES recordings_test.cpp LIBS mwf_recordings mwf_slam_factory)
