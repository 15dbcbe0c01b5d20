# Graph SLAM on the CARMEN logs: a runner for the real-data protocol (benchmarks: bench/perf/).
add_executable(graph_carmen graph_carmen.cpp)
target_link_libraries(graph_carmen PRIVATE mwf_slam_graph)
mwf_warnings(graph_carmen)
