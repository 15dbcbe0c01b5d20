mwf_library(mwf_config SOURCES yaml_reader.cpp yaml_override.cpp LIBS yaml-cpp)
mwf_test(mwf_config_test SOURCES yaml_reader_test.cpp yaml_override_test.cpp LIBS mwf_config)
