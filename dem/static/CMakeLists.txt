# granlab_dem_static: the static path (docs/physics.md section 5): the bond network's
# CHOLMOD factor with rank updates per crack, and the events followed to failure.
add_library(granlab_dem_static
  static_factor.cc
  static_network.cc)
target_include_directories(granlab_dem_static PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_dem_static PUBLIC granlab_dem granlab_core PRIVATE SuiteSparse::CHOLMOD)
target_compile_options(granlab_dem_static PRIVATE -fno-math-errno)
