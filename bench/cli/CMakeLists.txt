# The `mwf` program: every cmd_*.cpp here is one subcommand. It is the front end: it links the
# libraries its commands use, listed here; no lower layer names it.
file(GLOB MWF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mwf ${MWF_CLI_SOURCES})
target_link_libraries(mwf PRIVATE
  CLI11::CLI11
  mwf_runner mwf_recordings mwf_slam_factory  # the one runner, its sources and the SLAM factory
  mwf_run                  # mwf run (bench/run)
  mwf_sim mwf_sim_record   # mwf sim
  mwf_scenario             # mwf validate, worlds and scenarios
  mwf_slam_rbpf mwf_slam_graph mwf_pipeline  # mwf slam
  mwf_carmen mwf_ros_msgs  # logs and bags read and written
  mwf_eval                 # mwf eval-map
  mwf_eval_tracking_bag    # mwf track, mwf eval-tracking
  mwf_train_legs           # mwf train-legs
  mwf_export mwf_json_io mwf_render mwf_scene_picture)  # maps, trajectories, JSON, pictures
target_include_directories(mwf PRIVATE ${PROJECT_SOURCE_DIR})
mwf_warnings(mwf)

# mwf_cli_test(NAME SCRIPT LABEL [ARG...]): runs `sh tests/SCRIPT MWF [ARG...] WORK_DIR`, WORK_DIR a folder
# of its own under the build tree. Scripts exit 0 on success; a `data` script exits 77 to skip when
# ../shared/data is absent.
function(mwf_cli_test name script label)
  string(REPLACE "." "_" work ${name})
  add_test(NAME ${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/${script} $<TARGET_FILE:mwf> ${ARGN}
                                   ${CMAKE_CURRENT_BINARY_DIR}/${work})
  set_tests_properties(${name} PROPERTIES LABELS ${label})
  if(label STREQUAL "data")
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()

# `mwf slam` on a real bag without odometry (skipped when ../shared/data is absent).
mwf_cli_test(cli.SlamOnABagWithoutOdometry slam_bag.sh data ${MWF_SHARED_DIR})
# `mwf track` takes --set and --config as every command (skipped when ../shared/data is absent).
mwf_cli_test(cli.TrackTakesModuleParameters track_params.sh data ${MWF_SHARED_DIR})
# `mwf slam` on a CARMEN log of RAWLASER1 and ODOM lines made from a real log (skipped likewise).
mwf_cli_test(cli.SlamOnARawLaserLog slam_rawlaser.sh data ${MWF_SHARED_DIR})
# The parameter sweep script over `mwf run --set` (simulation only).
mwf_cli_test(cli.SweepOfZeta sweep.sh scenario ${PROJECT_SOURCE_DIR})
# `mwf sim --set` (simulation only).
mwf_cli_test(cli.SimWithSet sim_set.sh scenario ${PROJECT_SOURCE_DIR})
# Bad input to `mwf validate` and `mwf slam` (hand-made files).
mwf_cli_test(cli.BadInputIsAClearError bad_input.sh unit)
# bench/experiments/results_md.py (RESULTS.md from results.sh's outputs) on a tiny fake output folder.
mwf_cli_test(cli.ResultsMdFromAFakeOutputFolder results_md.sh unit ${PROJECT_SOURCE_DIR})
# `mwf run`'s list of written files, and far-away world coordinates rejected at load time.
mwf_cli_test(cli.RunListsItsFilesAndRejectsFarWorlds run_checks.sh scenario)
# The graph back end on fuzzed command lines and logs, and a run too short to map.
mwf_cli_test(cli.GraphBackendRobustness graph_robustness.sh scenario ${PROJECT_SOURCE_DIR})
