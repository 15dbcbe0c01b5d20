# mwf_export: map_server maps (pgm + yaml), PGM reader, OctoMap (.bt) export, TUM / `t x y theta` trajectories.
mwf_library(mwf_export
  SOURCES pgm.cpp map_io.cpp octomap_export.cpp trajectory_io.cpp
  LIBS mwf_types mwf_config ${OCTOMAP_LIBRARIES})
target_include_directories(mwf_export SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
# mwf_json_io: JSON files through nlohmann/json (ordered keys, dump(2), errors naming the file).
mwf_library(mwf_json_io SOURCES json_io.cpp LIBS nlohmann_json::nlohmann_json)
mwf_test(mwf_json_io_test LABEL unit SOURCES json_io_test.cpp LIBS mwf_json_io)
mwf_test(mwf_export_test LABEL unit SOURCES export_test.cpp LIBS mwf_export)
