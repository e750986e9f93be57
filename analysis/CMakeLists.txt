add_library(granlab_analysis
  wave_estimators.cc)
target_include_directories(granlab_analysis PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_analysis PUBLIC GSL::gsl)
