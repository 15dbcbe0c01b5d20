# The `mwf` program: every cmd_*.cpp here is one subcommand. Libraries that commands need are added
# with mwf_cli_link(...) from their own CMakeLists and linked at the end of the top-level file.
file(GLOB MWF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mwf ${MWF_CLI_SOURCES})
target_link_libraries(mwf PRIVATE CLI11::CLI11)
target_include_directories(mwf PRIVATE ${PROJECT_SOURCE_DIR})
mwf_warnings(mwf)

# Command-line checks on real data (skipped, exit 77, when ../shared/data is absent).
add_test(NAME cli.SlamOnABagWithoutOdometry
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/slam_bag.sh $<TARGET_FILE:mwf> ${MWF_SHARED_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_slam_bag)
set_tests_properties(cli.SlamOnABagWithoutOdometry PROPERTIES LABELS data SKIP_RETURN_CODE 77)

# The parameter sweep script over `mwf run --set` (simulation only, no data needed).
add_test(NAME cli.SweepOfZeta
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/sweep.sh $<TARGET_FILE:mwf> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep)
set_tests_properties(cli.SweepOfZeta PROPERTIES LABELS scenario)

# `mwf sim --set` (simulation only, no data needed).
add_test(NAME cli.SimWithSet
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/sim_set.sh $<TARGET_FILE:mwf> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_sim_set)
set_tests_properties(cli.SimWithSet PROPERTIES LABELS scenario)

# Bad input to `mwf validate` and `mwf slam` (hand-made files, no data needed).
add_test(NAME cli.BadInputIsAClearError
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad_input.sh $<TARGET_FILE:mwf> ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input)
set_tests_properties(cli.BadInputIsAClearError PROPERTIES LABELS unit)

# `mwf run`'s list of written files, and far-away world coordinates rejected at load time.
add_test(NAME cli.RunListsItsFilesAndRejectsFarWorlds
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_checks.sh $<TARGET_FILE:mwf>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_run_checks)
set_tests_properties(cli.RunListsItsFilesAndRejectsFarWorlds PROPERTIES LABELS scenario)

# The graph back end on fuzzed command lines and logs, and a run too short to map (no data needed).
add_test(NAME cli.GraphBackendRobustness
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/graph_robustness.sh $<TARGET_FILE:mwf> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_graph_robustness)
set_tests_properties(cli.GraphBackendRobustness PROPERTIES LABELS scenario)
