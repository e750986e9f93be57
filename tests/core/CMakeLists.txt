add_executable(test_core
  elastic_test.cc
  toml_input_test.cc
  output_test.cc
  sha256_test.cc
  h5_util_test.cc)
target_link_libraries(test_core PRIVATE granlab_core GTest::gtest_main)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
# Tiers (tests/README.md): the elastic relations against their definitions are verification;
# the reader, the outputs and the signals are unit.
granlab_test_tiers(test_core Elastic)
