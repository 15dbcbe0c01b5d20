# SLAM on the CARMEN logs of ../shared/data (the real-data protocol): graph_carmen runs the graph
# back end on a text log with carmen_graph.yaml. The rbpf runner is in bench/slam_bench/ for now.
add_executable(graph_carmen graph_carmen.cpp)
target_link_libraries(graph_carmen PRIVATE mwf_slam_graph)
mwf_warnings(graph_carmen)
