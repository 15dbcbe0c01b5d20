# SLAM on the CARMEN logs of ../shared/data (the real-data protocol of ../shared/data/README.md): the
# rbpf runner on a degraded log scored by ATE (carmen_run, also behind bench/perf/rbpf_bench.cpp), its
# real-data test, and the back ends' settings for those logs (carmen_rbpf.yaml, carmen_graph.yaml:
# `mwf slam LOG --slam rbpf|graph --slam-config bench/carmen_slam/carmen_<back end>.yaml`).
mwf_library(mwf_carmen_slam SOURCES carmen_run.cpp LIBS mwf_slam_rbpf mwf_carmen mwf_eval)
mwf_test(mwf_slam_data_test LABEL data SOURCES rbpf_data_test.cpp LIBS mwf_carmen_slam)
