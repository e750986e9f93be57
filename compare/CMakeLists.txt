# granlab_compare: the end-to-end check of the DEM against the continuum as a library: the
# wave-sample laws (wave_fit), the wave tests (wave_check), the static stiffness
# (static_check), the square array's strengths (strength_check), the report, and the demo
# pipeline that runs them after the paper's Table 1.
add_library(granlab_compare
  compare.cc
  wave_fit.cc
  wave_check.cc
  static_check.cc
  strength_check.cc
  report.cc
  demo.cc
  demo_report.cc)
target_include_directories(granlab_compare PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_compare PUBLIC granlab_core granlab_analysis granlab_dem_scene granlab_dem_labs granlab_plot granlab_lab
  granlab_continuum granlab_calibrate nlohmann_json::nlohmann_json)
