# The closed-loop simulated run behind `mwf run`: simulator → core pipeline → follower, metrics and
# the run folder.
mwf_library(mwf_run SOURCES run_config.cpp run_metrics.cpp run_scenario.cpp run_outputs.cpp timed_slam.cpp peak_memory.cpp
            module_defaults.cpp
            LIBS mwf_runner mwf_slam_factory mwf_pipeline mwf_follow mwf_sim mwf_scenario mwf_slam_rbpf mwf_slam_graph mwf_eval_tracking mwf_eval mwf_export mwf_json_io mwf_render)
mwf_test(mwf_run_test LABEL unit SOURCES timed_slam_test.cpp run_config_test.cpp LIBS mwf_run)
