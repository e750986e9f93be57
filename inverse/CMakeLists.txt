# granlab_inverse: NLopt inverse studies: the study file, the laboratories behind it (the wave
# laboratory and, for K_Ic, the Griffith laboratory with calibrate's fit), the objective with
# its cache and HDF5 log, the optimiser and its validation stage, the verification and the
# Table 1 predictions (lab's Table 1), and their JSON report; the network model (granlab_network)
# places the start when a study asks for it.
add_library(granlab_inverse
  inverse.cc
  inverse_log.cc
  laboratories.cc
  network_start.cc
  packings.cc
  report.cc
  run.cc
  stages.cc
  study.cc)
target_include_directories(granlab_inverse PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_inverse
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE granlab_core granlab_ensemble granlab_dem granlab_dem_scene granlab_dem_labs granlab_calibrate granlab_lab granlab_network NLopt::nlopt hdf5::hdf5)
