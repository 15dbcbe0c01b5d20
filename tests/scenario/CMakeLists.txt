mwf_test(mwf_closed_loop_test LABEL scenario SOURCES closed_loop_test.cpp LIBS mwf_run)
