mwf_library(mwf_pipeline SOURCES odometry_buffer.cpp pipeline.cpp
            LIBS mwf_types mwf_perception mwf_tracking mwf_tracking_detect mwf_filter)
mwf_test(mwf_pipeline_test SOURCES odometry_buffer_test.cpp LIBS mwf_pipeline)
