# granlab_calibrate: Ceres fits of the DEM results into constitutive constants, and the law file.
# The through-the-continuum elastic fit runs the continuum (granlab_continuum, which knows
# nothing of calibrate) and reads it with the shared estimators (granlab_analysis).

add_library(granlab_calibrate
  continuum_fit.cc
  orthotropic_fit.cc
  csv.cc
  elastic.cc
  griffith.cc
  lattice.cc
  law.cc
  solve.cc)
target_include_directories(granlab_calibrate PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_calibrate
  PUBLIC granlab_core Ceres::ceres Eigen3::Eigen nlohmann_json::nlohmann_json granlab_continuum granlab_analysis)
