mwf_library(mwf_eval_tracking SOURCES clear_mot.cpp LIBS mwf_tracking Eigen3::Eigen)
mwf_test(mwf_eval_tracking_test SOURCES clear_mot_test.cpp LIBS mwf_eval_tracking)
