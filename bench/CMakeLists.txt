# Speed, not correctness: Google Benchmark programs (never run by ctest).
add_executable(bench_dem bench_dem.cc)
target_link_libraries(bench_dem PRIVATE granlab_dem benchmark::benchmark)
