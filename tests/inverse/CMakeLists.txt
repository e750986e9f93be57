# The inverse studies: study files, the objective and its log, the stages.
include(GoogleTest)
add_executable(test_inverse
  failure_test.cc
  log_test.cc
  inverse_test.cc
  network_start_test.cc
  griffith_cache_test.cc)
target_link_libraries(test_inverse PRIVATE granlab_inverse granlab_core hdf5::hdf5 GTest::gtest_main)
target_compile_definitions(test_inverse PRIVATE GRANLAB_STUDY_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
gtest_discover_tests(test_inverse DISCOVERY_TIMEOUT 60)
# Tiers (tests/README.md): the surrogate's known optimum and the exact toughness scaling are
# verification; parsing, the objective, the log and the stages are unit.
granlab_test_tiers(test_inverse Surrogate NetworkStartPlacement FailedEvaluation.StudyStartingInAFailingRegionGoesOnAndCountsThem GriffithTarget.MacroscopicToughnessScalesExactlyWithBondToughness)
