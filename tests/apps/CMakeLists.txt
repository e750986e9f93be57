# The command line's contract (docs/cli.md), command by command, on the built granlab: --help,
# exit code 2 with a message naming the bad input, --json printing one JSON object and nothing
# else. All unit: each run takes the cheapest input that reaches the code under test.
# granlab_test_cli runs the binary; the regression driver (tests/regression) uses it too.
add_library(granlab_test_cli STATIC
  run_granlab.cc)
target_include_directories(granlab_test_cli PUBLIC ${CMAKE_SOURCE_DIR})

add_executable(test_apps
  bad_input_test.cc
  help_test.cc
  json_output_test.cc
  outputs_test.cc
  restart_test.cc
  result_checks_test.cc)
# granlab_core: the data folder (core/data_dir.h) the commands read; granlab_dem: the HDF5
# outputs the restart tests compare.
target_link_libraries(test_apps PRIVATE granlab_test_cli granlab_core granlab_dem_scene hdf5::hdf5 nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(test_apps PRIVATE GRANLAB_BINARY="$<TARGET_FILE:granlab>")
add_dependencies(test_apps granlab)
gtest_discover_tests(test_apps DISCOVERY_TIMEOUT 60)
granlab_test_tiers(test_apps)

# The bad-input table: every input of every command, malformed one way per row, refused up
# front (bad_input_table.h). Unit: each row exits within a fraction of a second.
add_executable(test_bad_input_table
  bad_input_table_test.cc
  bad_input_table_fits_test.cc)
target_link_libraries(test_bad_input_table PRIVATE granlab_test_cli granlab_core nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_bad_input_table PRIVATE GRANLAB_BINARY="$<TARGET_FILE:granlab>")
add_dependencies(test_bad_input_table granlab)
gtest_discover_tests(test_bad_input_table DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 30)
granlab_test_tiers(test_bad_input_table)
