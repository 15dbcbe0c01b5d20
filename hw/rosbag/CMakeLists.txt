# ROS bag 2.0 reader/writer (no ROS needed); bz2 chunks through libbz2, lz4 chunks through liblz4's frame
# API when it is installed (else lz4 chunks are reported as unsupported).
find_package(BZip2 REQUIRED)
pkg_check_modules(MWF_LZ4 QUIET IMPORTED_TARGET liblz4)
mwf_library(mwf_rosbag SOURCES record_io.cpp chunk_codec.cpp bag_reader.cpp bag_writer.cpp LIBS BZip2::BZip2)
if(MWF_LZ4_FOUND)
  target_link_libraries(mwf_rosbag PUBLIC PkgConfig::MWF_LZ4)
  target_compile_definitions(mwf_rosbag PUBLIC MWF_HAVE_LZ4=1)
endif()
mwf_test(mwf_hw_rosbag_test LABEL unit SOURCES bag_test.cpp LIBS mwf_rosbag)
