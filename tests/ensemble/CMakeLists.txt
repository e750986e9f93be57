# The ensemble on one rank: order, failures, nesting (the MPI cases: tests/mpi/).
include(GoogleTest)
add_executable(test_ensemble ensemble_test.cc)
target_link_libraries(test_ensemble PRIVATE granlab_ensemble granlab_core GTest::gtest_main)
gtest_discover_tests(test_ensemble DISCOVERY_TIMEOUT 60)
granlab_test_tiers(test_ensemble)
