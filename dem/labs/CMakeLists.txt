# granlab_dem_labs: the DEM laboratories: the wave test (P and S speeds), the Griffith test
# (the first new break of a pre-cracked sample, static and dynamic) and the static uniaxial
# test along and across the deposition.
add_library(granlab_dem_labs
  wave_lab.cc
  griffith.cc
  uniaxial.cc)
target_include_directories(granlab_dem_labs PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_dem_labs PUBLIC granlab_dem granlab_dem_static granlab_dem_scene granlab_core granlab_analysis)
