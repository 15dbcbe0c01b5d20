mwf_library(mwf_config SOURCES yaml_reader.cpp LIBS yaml-cpp)
mwf_test(mwf_config_test SOURCES yaml_reader_test.cpp LIBS mwf_config)
