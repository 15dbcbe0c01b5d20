# mwf_eval: ADNN map error (PCA + ICP registration, both directions), exact geometry maps, ATE / RPE.
mwf_library(mwf_eval
  SOURCES adnn.cpp geometry_map.cpp trajectory_error.cpp
  LIBS mwf_types mwf_scenario mwf_json_io nanoflann::nanoflann Eigen3::Eigen)
mwf_test(mwf_eval_test LABEL unit SOURCES adnn_test.cpp geometry_map_test.cpp trajectory_error_test.cpp LIBS mwf_eval)
mwf_test(mwf_eval_io_test LABEL unit SOURCES eval_io_test.cpp LIBS mwf_eval mwf_export mwf_render)
