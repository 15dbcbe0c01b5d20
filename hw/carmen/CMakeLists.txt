# CARMEN log reader/writer (gzip through zlib).
mwf_library(mwf_carmen SOURCES carmen_reader.cpp carmen_writer.cpp LIBS mwf_types ZLIB::ZLIB)
mwf_test(mwf_hw_carmen_test LABEL unit SOURCES carmen_test.cpp carmen_mount_units_test.cpp LIBS mwf_carmen)
mwf_test(mwf_hw_carmen_data_test LABEL data SOURCES carmen_data_test.cpp LIBS mwf_carmen)
