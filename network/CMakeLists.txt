# granlab_network: the analytic elastic model of a bond network (docs/physics.md section 10):
# the affine, Rayleigh-Ritz and exact plane stiffness of a window of a sample, from the DEM's
# own linearised bond blocks (granlab_dem), the exact one through CHOLMOD (granlab_core's
# workspace); and the scene-level report the command prints.
add_library(granlab_network
  effective_elastic.cc
  power_cells.cc
  report.cc)
target_include_directories(granlab_network PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_network PUBLIC granlab_core granlab_dem granlab_dem_scene granlab_dem_labs Eigen3::Eigen nlohmann_json::nlohmann_json)
