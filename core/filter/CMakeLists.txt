mwf_library(mwf_filter SOURCES people_filter.cpp LIBS mwf_types mwf_config Eigen3::Eigen)
mwf_test(mwf_filter_test SOURCES people_filter_test.cpp LIBS mwf_filter)
