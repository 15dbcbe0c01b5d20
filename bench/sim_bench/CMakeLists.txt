# Google Benchmark of the simulator: 1081-beam scan, whole 2-people corridor run with logging.
if(TARGET benchmark::benchmark AND MWF_BUILD_BENCH)
  add_executable(sim_bench sim_bench.cpp)
  target_link_libraries(sim_bench PRIVATE mwf_sim_record mwf_sim benchmark::benchmark)
  target_compile_definitions(sim_bench PRIVATE MWF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mwf_warnings(sim_bench)
endif()
