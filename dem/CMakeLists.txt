add_library(granlab_dem
  # the sample's state and the bond and contact laws
  state.cc
  bond_stiffness.cc
  bond_kernel.cc
  bond_kernel_vector.cc
  integrator_vector.cc
  contact.cc
  world.cc
  # the linearised network, the stable step and the static path
  linear_stiffness.cc
  stable_step.cc
  static_factor.cc
  static_network.cc
  crack_growth.cc
  # a run: the step loop and its energy ledger
  energy_ledger.cc
  simulation.cc
  run_plan.cc
  # the scene path: parsing, sample, world, probes, prepared run
  scene_file.cc
  sample.cc
  deposit.cc
  deposit_cache.cc
  reorder.cc
  build_world.cc
  probes.cc
  run_options.cc
  run_summary.cc
  run_scene.cc
  size_estimate.cc
  porosity.cc
  trim.cc
  hdf5_io.cc
  checkpoint.cc
  frames.cc
  # the laboratories
  wave_lab.cc
  griffith.cc
  uniaxial.cc)
target_include_directories(granlab_dem PUBLIC ${CMAKE_SOURCE_DIR})
# Public: the headers include analysis/ and Eigen, and the functions throw core/'s error
# kinds (InputError, UnstableError) to their callers. Private: GSL (the strip integrals,
# the porosity window), HDF5 (outputs and the sample cache), CHOLMOD (the static path's
# factor), Highway (the vector bond kernel) and OpenMP (the kernels' pragmas).
target_link_libraries(granlab_dem PUBLIC granlab_core granlab_analysis Eigen3::Eigen PRIVATE GSL::gsl hdf5::hdf5 SuiteSparse::CHOLMOD hwy::hwy)
if(GRANLAB_OPENMP)
  target_link_libraries(granlab_dem PRIVATE OpenMP::OpenMP_CXX)
endif()
# The kernels never read errno: without this a square root keeps a library-call fallback
# whose register saves and restores cost as much as the bond law itself.
target_compile_options(granlab_dem PRIVATE -fno-math-errno)
# The vector bond kernel must give the scalar loop's bits: no fused multiply-adds in either
# (the AVX2 and AVX-512 targets have FMA, and GCC contracts vector intrinsics too).
set_source_files_properties(bond_kernel.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# GCC 12 still fuses an SLP-vectorised (a b - c d, a d + c b) into vfmaddsub under
# -ffp-contract=off (seen in the scalar lanes of this file on the AVX2 target).
set_source_files_properties(bond_kernel_vector.cc integrator_vector.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-tree-slp-vectorize")
