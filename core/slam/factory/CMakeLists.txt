# The one SLAM factory (back end by name, from the rbpf: and graph: sections).
mwf_library(mwf_slam_factory SOURCES slam_factory.cpp LIBS mwf_slam_rbpf mwf_slam_graph mwf_config)
