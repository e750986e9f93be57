# tests for network: the analytic elastic model of a bond network
add_executable(test_network
  effective_elastic_test.cc
  lattice_window_test.cc
  power_cells_test.cc
  command_test.cc)
target_link_libraries(test_network PRIVATE granlab_network granlab_calibrate GTest::gtest_main)
target_compile_definitions(test_network PRIVATE GRANLAB_BINARY="$<TARGET_FILE:granlab>"
  GRANLAB_SCENE_DIR="${CMAKE_SOURCE_DIR}/data/scenes")
add_dependencies(test_network granlab)
gtest_discover_tests(test_network DISCOVERY_TIMEOUT 60)
# Tiers (tests/README.md): the lattices' closed forms, the bounds' order and Hill-Mandel are
# verification; the window's bookkeeping and the command's contract are unit.
granlab_test_tiers(test_network NetworkLattice NetworkBounds NetworkAffine)
