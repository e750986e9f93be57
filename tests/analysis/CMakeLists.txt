add_executable(test_analysis
  wave_estimators_test.cc)
target_link_libraries(test_analysis PRIVATE granlab_analysis GTest::gtest_main)
gtest_discover_tests(test_analysis)
# Tiers (tests/README.md): the estimators on analytic signals are verification; malformed and
# edge-case records are unit.
granlab_test_tiers(test_analysis WaveEstimatorsDalembert WaveEstimatorsChain FundamentalPeriod CountCycles)
