# Continuum solver: unit tests (one element, patch, mesh, scene files) and verification (wave
# speeds, energy, stability, stress intensity, convergence) against analytic results.
add_executable(test_continuum
  elastic_operator_test.cc
  explicit_dynamics_test.cc
  fracture_test.cc
  scene_test.cc)
target_link_libraries(test_continuum PRIVATE granlab_continuum GTest::gtest_main)
gtest_discover_tests(test_continuum DISCOVERY_TIMEOUT 60)
