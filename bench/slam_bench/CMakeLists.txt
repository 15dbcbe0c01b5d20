# rbpf on the CARMEN logs: the runner (also behind bench/perf/rbpf_bench.cpp) and the real-data test.
mwf_library(mwf_slam_bench_support SOURCES carmen_run.cpp LIBS mwf_slam_rbpf mwf_carmen)
mwf_test(mwf_slam_data_test LABEL data SOURCES rbpf_data_test.cpp LIBS mwf_slam_bench_support)
