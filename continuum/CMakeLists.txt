# The continuum end-to-end check (docs/physics.md section 7): explicit plane FEM, fracture, scenes.
add_library(granlab_continuum
  material.cc
  mesh.cc
  elastic_operator.cc
  element_kernel.cc
  explicit_dynamics.cc
  fracture.cc
  scene.cc
  experiments.cc
  frames.cc
  report.cc
  modal_wave.cc
  bench.cc)
target_include_directories(granlab_continuum PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_continuum PUBLIC granlab_core granlab_analysis Eigen3::Eigen nlohmann_json::nlohmann_json)
# Highway: the vector element kernel, dispatched at run time (continuum/element_kernel.cc).
target_link_libraries(granlab_continuum PRIVATE hwy::hwy)
# The vector element kernel must give the scalar loop's bits: no fused multiply-adds (the
# AVX2 and AVX-512 targets have FMA, and GCC contracts vector intrinsics too).
set_source_files_properties(element_kernel.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
