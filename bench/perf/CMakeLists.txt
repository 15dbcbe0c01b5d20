# Google Benchmark programs, apart from product code: one file per program, target mwf_<file name>
# (build/bench/perf/mwf_sim_bench, ...). Built when Google Benchmark is found and MWF_BUILD_BENCH is on.
# Measured figures and their commands: bench/RESULTS.md.
if(NOT (TARGET benchmark::benchmark AND MWF_BUILD_BENCH))
  return()
endif()

# mwf_perf(NAME LIBS ...): the program mwf_NAME from NAME.cpp, linked with LIBS and Google Benchmark.
function(mwf_perf name)
  cmake_parse_arguments(A "" "" "LIBS" ${ARGN})
  add_executable(mwf_${name} ${name}.cpp)
  target_link_libraries(mwf_${name} PRIVATE ${A_LIBS} benchmark::benchmark)
  target_compile_definitions(mwf_${name} PRIVATE MWF_SHARED_DIR="${MWF_SHARED_DIR}"
                                                 MWF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mwf_warnings(mwf_${name})
endfunction()

# ADNN (PCA + ICP + both nearest-neighbour directions) on two corridor maps.
mwf_perf(adnn_bench LIBS mwf_eval)
# Graph SLAM: local SLAM per scan, loop-closure branch and bound, whole system per scan.
mwf_perf(graph_bench LIBS mwf_slam_graph)
# Leg detector: segmentation + 17 features + forest on a 1081-beam scan.
mwf_perf(perception_bench LIBS mwf_perception)
# rbpf: the filter update, and a whole Intel log when ../shared/data is present.
mwf_perf(rbpf_bench LIBS mwf_carmen_slam)
# Simulator: one 1081-beam scan, the whole 2-people corridor run with bag + CARMEN logging.
mwf_perf(sim_bench LIBS mwf_sim_record mwf_sim)
# Tracker update, and detect + track on a 1081-beam scan (synthetic_scene.hpp).
if(TARGET mwf_tracking_detect)
  mwf_perf(tracking_bench LIBS mwf_tracking_detect)
endif()
