# Graph SLAM tools: a CARMEN-log runner for the real-data protocol and Google Benchmarks.
add_executable(graph_carmen graph_carmen.cpp)
target_link_libraries(graph_carmen PRIVATE mwf_slam_graph)
mwf_warnings(graph_carmen)
if(TARGET benchmark::benchmark)
  add_executable(graph_bench graph_bench.cpp)
  target_link_libraries(graph_bench PRIVATE mwf_slam_graph benchmark::benchmark)
  mwf_warnings(graph_bench)
endif()
