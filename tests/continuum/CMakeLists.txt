# Continuum solver: unit tests (one element, patch, mesh, scene files) and verification (wave
# speeds, energy, stability, stress intensity, convergence) against analytic results.
add_executable(test_continuum
  elastic_operator_test.cc
  explicit_dynamics_test.cc
  fracture_test.cc
  scene_test.cc
  modal_wave_test.cc
  stability_test.cc
  bench_test.cc
  wave_reading_test.cc)
# granlab_analysis: the shared wave-speed estimators read the continuum's records.
target_link_libraries(test_continuum PRIVATE granlab_continuum granlab_analysis GTest::gtest_main)
# The command-line test runs the granlab binary (exit codes, docs/cli.md).
target_compile_definitions(test_continuum PRIVATE GRANLAB_BINARY="$<TARGET_FILE:granlab>")
add_dependencies(test_continuum granlab)
gtest_discover_tests(test_continuum DISCOVERY_TIMEOUT 60)
# Tiers (tests/README.md), as the comment above: the verification suites below; the unit ones
# are the element and patch tests, mesh, scene files, force-kernel colouring, bench entry
# points and the command line's exit code 3.
granlab_test_tiers(test_continuum
  Fracture LongRun WaveReading ModalWave Experiments WaveSpeed Energy
  Stability.TimeStepSweepAcrossTheExactLimit Stability.StepAboveStableStepIsDetected)
