# mwf_export: map_server maps (pgm + yaml), PGM reader, OctoMap (.bt) export, TUM / `t x y theta` trajectories.
mwf_library(mwf_export
  SOURCES pgm.cpp map_io.cpp octomap_export.cpp trajectory_io.cpp
  LIBS mwf_types mwf_config ${OCTOMAP_LIBRARIES})
target_include_directories(mwf_export SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
mwf_test(mwf_export_test LABEL unit SOURCES export_test.cpp LIBS mwf_export)
