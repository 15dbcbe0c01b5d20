# Google Benchmark of the tracker and of the detect + track step (issue 3 "Speed").
if(TARGET benchmark::benchmark AND TARGET mwf_tracking_detect)
  add_executable(mwf_tracking_bench tracking_bench.cpp)
  target_link_libraries(mwf_tracking_bench PRIVATE mwf_tracking_detect benchmark::benchmark)
  target_include_directories(mwf_tracking_bench PRIVATE ${PROJECT_SOURCE_DIR})
  mwf_warnings(mwf_tracking_bench)
endif()
