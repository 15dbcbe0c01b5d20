# ROS 1 message codecs (LaserScan, Odometry, TFMessage, PoseArray, Twist, leg_tracker Person and PersonArray),
# md5sums, typed bag helpers and tf chains between frames (tf_tree).
mwf_library(mwf_ros_msgs SOURCES ros_serialization.cpp ros_md5.cpp msg_definitions.cpp messages.cpp
                                 conversions.cpp bag_io.cpp tf_tree.cpp
                         LIBS mwf_rosbag mwf_types)
mwf_test(mwf_hw_ros_msgs_test LABEL unit SOURCES messages_test.cpp tf_tree_test.cpp LIBS mwf_ros_msgs)
mwf_test(mwf_hw_ros_msgs_data_test LABEL data SOURCES real_bags_test.cpp LIBS mwf_ros_msgs)
