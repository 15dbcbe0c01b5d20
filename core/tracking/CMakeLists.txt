mwf_library(mwf_tracking SOURCES munkres.cpp kalman.cpp local_grid.cpp tracker.cpp tracker_config.cpp
            LIBS mwf_types mwf_config Eigen3::Eigen)
mwf_test(mwf_tracking_test SOURCES munkres_test.cpp kalman_test.cpp tracker_test.cpp tracker_initiation_test.cpp
         tracker_config_test.cpp
         LIBS mwf_tracking)
# Detector → tracker glue (needs core/perception, added before this folder).
if(TARGET mwf_perception)
  mwf_library(mwf_tracking_detect SOURCES detector_input.cpp LIBS mwf_tracking mwf_perception)
  mwf_test(mwf_tracking_detect_test SOURCES detector_input_test.cpp LIBS mwf_tracking_detect)
endif()
