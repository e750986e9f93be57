# The continuum end-to-end check (docs/physics.md section 7): explicit plane FEM, fracture, scenes.
add_library(granlab_continuum
  material.cc
  mesh.cc
  elastic_operator.cc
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
