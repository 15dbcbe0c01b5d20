mwf_test(mwf_defaults_file_test LABEL unit SOURCES defaults_file_test.cpp LIBS mwf_run)
