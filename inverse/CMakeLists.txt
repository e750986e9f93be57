# granlab_inverse: NLopt inverse studies: the study file, the objective with its cache and
# HDF5 log, the optimiser and its validation stage.
add_library(granlab_inverse
  inverse.cc
  inverse_log.cc
  study.cc)
target_include_directories(granlab_inverse PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_inverse
  PUBLIC granlab_core
  PRIVATE granlab_dem granlab_calibrate NLopt::nlopt hdf5::hdf5)
