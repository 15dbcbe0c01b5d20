# Graph SLAM Google Benchmarks. CARMEN logs run through `mwf slam LOG --slam graph --config
# bench/graph_bench/carmen.yaml` (trajectory.txt for shared/tools/ate.py, map.pgm, metrics.json).
if(TARGET benchmark::benchmark)
  add_executable(graph_bench graph_bench.cpp)
  target_link_libraries(graph_bench PRIVATE mwf_slam_graph benchmark::benchmark)
  mwf_warnings(graph_bench)
endif()
