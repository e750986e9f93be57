# granlab_dem_scene: input and output of the DEM: the scene reader, the sample and the run a
# scene builds (with the deposit cache), the run's HDF5 file, checkpoints, ParaView frames,
# the run's summary and `granlab run` as a library call.
add_library(granlab_dem_scene
  scene_file.cc
  sample.cc
  deposit_cache.cc
  build_world.cc
  run_options.cc
  size_estimate.cc
  hdf5_io.cc
  checkpoint.cc
  frames.cc
  run_summary.cc
  run_scene.cc)
target_include_directories(granlab_dem_scene PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_dem_scene PUBLIC granlab_dem granlab_core nlohmann_json::nlohmann_json PRIVATE hdf5::hdf5)
