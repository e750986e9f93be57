add_library(granlab_plot
  plot.cc
  scales.cc)
target_include_directories(granlab_plot PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_plot PUBLIC PkgConfig::CAIRO)
