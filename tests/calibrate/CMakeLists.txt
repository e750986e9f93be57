# tests for calibrate
include(GoogleTest)
add_executable(test_calibrate
  continuum_fit_test.cc
  csv_test.cc
  elastic_test.cc
  griffith_test.cc
  lattice_test.cc
  orthotropic_fit_test.cc
  simulation_cache_test.cc
  law_test.cc)
target_link_libraries(test_calibrate PRIVATE granlab_calibrate GTest::gtest_main)
target_compile_definitions(test_calibrate PRIVATE
  GRANLAB_CALIBRATE_DATA_DIR="${CMAKE_SOURCE_DIR}/data/calibrate"
  GRANLAB_STUDY_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
gtest_discover_tests(test_calibrate DISCOVERY_TIMEOUT 60)
# Tiers (tests/README.md): fits that recover the known law behind synthetic data, the
# equations against Table 1, exact scalings; the rest (files, parsing, logs, studies) are unit.
granlab_test_tiers(test_calibrate
  ElasticEquations ElasticFit GriffithFit SquareLattice LatticeFit OrthotropicFit ContinuumFit)
