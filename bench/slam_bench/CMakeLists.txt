# rbpf on the CARMEN logs: the runner, the real-data test and the benchmarks.
mwf_library(mwf_slam_bench_support SOURCES carmen_run.cpp LIBS mwf_slam_rbpf mwf_carmen)
mwf_test(mwf_slam_data_test LABEL data SOURCES rbpf_data_test.cpp LIBS mwf_slam_bench_support)
if(TARGET benchmark::benchmark)
  add_executable(mwf_slam_bench rbpf_bench.cpp)
  target_link_libraries(mwf_slam_bench PRIVATE mwf_slam_bench_support benchmark::benchmark)
  target_compile_definitions(mwf_slam_bench PRIVATE MWF_SHARED_DIR="${MWF_SHARED_DIR}")
  mwf_warnings(mwf_slam_bench)
endif()
