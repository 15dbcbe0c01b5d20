# The leg-model trainer behind `mwf train-legs`: labelled scans from real bags (real_data) and from
# simulation (sim_data), forest training and held-out precision/recall (train_legs), and their tests.
set(_sources real_data.cpp train_legs.cpp)
set(_libs mwf_perception mwf_ros_msgs mwf_json_io)
if(TARGET mwf_sim AND TARGET mwf_scenario)  # sim/ is added before bench/
  list(APPEND _sources sim_data.cpp)
  list(APPEND _libs mwf_sim mwf_scenario)
endif()
mwf_library(mwf_train_legs SOURCES ${_sources} LIBS ${_libs})
target_compile_definitions(mwf_train_legs PRIVATE MWF_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
if(TARGET mwf_sim AND TARGET mwf_scenario)
  target_compile_definitions(mwf_train_legs PUBLIC MWF_PERCEPTION_HAVE_SIM=1)
endif()
mwf_test(mwf_train_legs_data_test LABEL data SOURCES real_data_test.cpp LIBS mwf_train_legs)
if(TARGET mwf_sim AND TARGET mwf_scenario)
  mwf_test(mwf_train_legs_sim_test LABEL scenario SOURCES sim_data_test.cpp LIBS mwf_train_legs)
endif()
