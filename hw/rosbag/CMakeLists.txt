# ROS bag 2.0 reader/writer (no ROS needed); bz2 chunks through libbz2.
find_package(BZip2 REQUIRED)
mwf_library(mwf_rosbag SOURCES record_io.cpp chunk_codec.cpp bag_reader.cpp bag_writer.cpp LIBS BZip2::BZip2)
mwf_test(mwf_hw_rosbag_test LABEL unit SOURCES bag_test.cpp LIBS mwf_rosbag)
