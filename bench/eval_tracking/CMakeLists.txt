mwf_library(mwf_eval_tracking SOURCES clear_mot.cpp truth_frames.cpp sector_options.cpp LIBS mwf_tracking mwf_json_io Eigen3::Eigen)
mwf_test(mwf_eval_tracking_test SOURCES clear_mot_test.cpp sector_options_test.cpp LIBS mwf_eval_tracking)
# Detector + tracker over ROS bags and CLEAR-MOT against a truth topic (hw/ and core/perception).
if(TARGET mwf_tracking_detect AND TARGET mwf_ros_msgs AND TARGET mwf_slam_graph)
  mwf_library(mwf_eval_tracking_bag SOURCES bag_run.cpp bag_outputs.cpp association_outputs.cpp
              LIBS mwf_eval_tracking mwf_recordings mwf_runner mwf_tracking_detect mwf_ros_msgs mwf_render mwf_slam_graph)
  mwf_test(mwf_eval_tracking_bag_test SOURCES bag_run_test.cpp LIBS mwf_eval_tracking_bag)
  # The leg_tracker_benchmarks recording in ../shared/data (skipped when absent).
  mwf_test(mwf_eval_tracking_data_test LABEL data SOURCES benchmark_data_test.cpp LIBS mwf_eval_tracking_bag)
endif()
# Scenario: two people crossing in simulation, ids must not swap.
if(TARGET mwf_tracking_detect AND TARGET mwf_sim)
  mwf_test(mwf_tracking_scenario_test LABEL scenario SOURCES tracking_scenario_test.cpp
           LIBS mwf_eval_tracking mwf_tracking_detect mwf_sim)
endif()
