add_library(granlab_dem
  state.cc
  bond_stiffness.cc
  bond_kernel.cc
  contact.cc
  linear_stiffness.cc
  stable_step.cc
  world.cc
  energy_ledger.cc
  simulation.cc
  scene.cc
  deposit.cc
  porosity.cc
  hdf5_io.cc
  wave_lab.cc
  crack_growth.cc
  static_network.cc
  griffith.cc
  uniaxial.cc
  reorder.cc)
target_include_directories(granlab_dem PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_dem PUBLIC granlab_core granlab_analysis Eigen3::Eigen GSL::gsl PRIVATE hdf5::hdf5)
# The kernels never read errno: without this a square root keeps a library-call fallback
# whose register saves and restores cost as much as the bond law itself.
target_compile_options(granlab_dem PRIVATE -fno-math-errno)
