# granlab_bench: the benchmark suite behind `granlab bench` (kernel timings, the run plan's
# saving, run time against error) and the lattice workload the benchmark programs share.
add_library(granlab_bench
  kernels.cc
  lattice.cc
  setup_bench.cc
  static_path.cc
  suite.cc
  tradeoffs.cc)
target_include_directories(granlab_bench PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_bench
  PUBLIC granlab_dem granlab_dem_static granlab_dem_scene granlab_dem_labs nlohmann_json::nlohmann_json
  PRIVATE granlab_core granlab_continuum granlab_lab granlab_plot)

# Speed, not correctness: Google Benchmark programs (never run by ctest).
if(GRANLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_dem bench_dem.cc)
  target_link_libraries(bench_dem PRIVATE granlab_bench granlab_dem benchmark::benchmark)
  # A fixed workload for instruction counts under callgrind (the README's kernel profile).
  add_executable(kernel_count kernel_count.cc)
  target_link_libraries(kernel_count PRIVATE granlab_bench granlab_dem)
  # Resident memory over many kernel calls in one process (docs/sanitizers.md).
  add_executable(kernel_memory kernel_memory.cc)
  target_link_libraries(kernel_memory PRIVATE granlab_dem)
endif()
