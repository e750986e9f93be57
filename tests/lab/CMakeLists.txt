# The lab's experiments as results: Table 1 over packings, its fit and its recipe scan.
include(GoogleTest)
add_executable(test_lab
  table1_ensemble_test.cc)
target_link_libraries(test_lab PRIVATE granlab_lab granlab_dem_labs granlab_dem_scene granlab_dem granlab_core GTest::gtest_main)
target_compile_definitions(test_lab PRIVATE GRANLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_lab DISCOVERY_TIMEOUT 60)
# Tiers (tests/README.md): the fit's optimality condition is verification; the statistics,
# the scaling of the changes, the Pareto marking, the scan file and the ensemble's bookkeeping
# are unit.
granlab_test_tiers(test_lab Table1Fit)
