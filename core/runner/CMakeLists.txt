# The one run loop (Runner) over a Source (the simulator, a recording, a live sensor) with sinks, and
# the one loader of the modules' configuration.
mwf_library(mwf_runner SOURCES runner.cpp recording.cpp pipeline_config.cpp
            LIBS mwf_pipeline mwf_follow mwf_slam_factory mwf_config mwf_types)
mwf_test(mwf_runner_test SOURCES runner_test.cpp LIBS mwf_runner)
