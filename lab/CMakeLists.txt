# granlab_lab: the paper's experiments as results a person or a script reads: the wave
# laboratory's JSON and figures, Table 1 beside the paper, crack-length lists.
add_library(granlab_lab
  wave_report.cc
  table1.cc
  table1_ensemble.cc
  table1_fit.cc
  table1_scan.cc
  table1_request.cc
  crack_list.cc
  griffith_sweep.cc
  griffith_figures.cc)
target_include_directories(granlab_lab PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_lab PUBLIC granlab_core granlab_dem granlab_dem_scene granlab_dem_labs granlab_plot nlohmann_json::nlohmann_json
  PRIVATE NLopt::nlopt)
