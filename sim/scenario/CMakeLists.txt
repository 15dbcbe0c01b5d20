# World geometry and scenario loaders (formats: worlds/README.md).
mwf_library(mwf_scenario SOURCES yaml_points.cpp geometry_loader.cpp geometry_query.cpp scenario.cpp
            LIBS mwf_config mwf_types mwf_agents yaml-cpp Eigen3::Eigen)
mwf_test(mwf_scenario_test SOURCES geometry_loader_test.cpp geometry_query_test.cpp scenario_test.cpp
         shipped_files_test.cpp LIBS mwf_scenario)
