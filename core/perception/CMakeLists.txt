# Leg detector (paper II-A): segmentation, 17 features, random forest (OpenCV RTrees).
mwf_library(mwf_perception
  SOURCES segmentation.cpp cluster_features.cpp leg_forest.cpp leg_detector.cpp perception_config.cpp
          leg_training.cpp
  LIBS mwf_types mwf_config mwf_opencv_ml)
target_compile_definitions(mwf_perception PRIVATE MWF_PERCEPTION_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")


mwf_test(mwf_perception_test LABEL unit
  SOURCES segmentation_test.cpp cluster_features_test.cpp leg_forest_test.cpp leg_detector_test.cpp
  LIBS mwf_perception)
