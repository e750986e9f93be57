# granlab_core: what every library shares: the error kinds (exit codes), the one TOML input
# reader and its error format, the elastic relations, number formatting, thread queries, and
# the law file (the one law type that calibrate writes and the continuum runs), and the
# SHA-256 of inputs for provenance (OpenSSL's libcrypto; libssl-dev, which libhdf5-dev needs),
# and the CHOLMOD workspace the two solvers' sparse factorisations share.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(granlab_core
  cholmod_util.cc
  command_line.cc
  data_dir.cc
  h5_util.cc
  input_file.cc
  interrupt.cc
  law.cc
  output.cc
  result_check.cc
  sha256.cc
  size_limits.cc
  toml_input.cc)
set_source_files_properties(data_dir.cc PROPERTIES COMPILE_DEFINITIONS GRANLAB_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
target_include_directories(granlab_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_core PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
# HDF5: the outputs' shared calls (h5_util), public because its header names hid_t; CHOLMOD
# likewise (cholmod_util.h names its types).
target_link_libraries(granlab_core PUBLIC hdf5::hdf5 SuiteSparse::CHOLMOD)
if(GRANLAB_OPENMP)
  target_link_libraries(granlab_core PUBLIC OpenMP::OpenMP_CXX)
endif()
