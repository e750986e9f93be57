# Speed, not correctness: Google Benchmark programs (never run by ctest).
add_executable(bench_dem bench_dem.cc)
target_link_libraries(bench_dem PRIVATE granlab_dem benchmark::benchmark)
# A fixed workload for instruction counts under callgrind (the README's kernel profile).
add_executable(kernel_count kernel_count.cc)
target_link_libraries(kernel_count PRIVATE granlab_dem)
