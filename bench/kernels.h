// Speed of the DEM kernels (`granlab bench`, parts "kernel" and "plan"): ns per bond update and
// per particle step over sizes, memory orders and threads; the machine's memory bandwidth; the
// run plan's saving on a wave test. Every time is the median of `reps` runs.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::bench {

nlohmann::json kernel_table(const std::vector<int>& sizes, int reps);
nlohmann::json memory_bandwidth(int reps);
nlohmann::json plan_speedup(const std::string& scene_path, int reps);

}  // namespace granlab::bench
