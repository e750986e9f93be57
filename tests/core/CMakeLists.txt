add_executable(test_core
  elastic_test.cc
  toml_input_test.cc
  output_test.cc)
target_link_libraries(test_core PRIVATE granlab_core GTest::gtest_main)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
