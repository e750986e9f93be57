#include "bench/suite.h"

#include <filesystem>
#include <iostream>
#include <vector>

#include "bench/kernels.h"
#include "bench/setup_bench.h"
#include "bench/static_path.h"
#include "bench/tradeoffs.h"
#include "core/data_dir.h"
#include "core/threads.h"

namespace granlab::bench {

nlohmann::json run_suite(const SuiteOptions& a) {
  if (!a.out.empty()) std::filesystem::create_directories(a.out);
  const int reps = a.quick ? 1 : 5;
  auto want = [&](const char* part) { return a.only.empty() || a.only == part; };
  nlohmann::json j;
  if (want("kernel")) {
    std::cerr << "bench: kernels (median of " << reps << ")\n";
    j["kernel"] = kernel_table(a.quick ? std::vector<int>{1000, 10000} : std::vector<int>{1000, 10000, 100000, 1000000}, reps);
    j["memory_bandwidth"] = memory_bandwidth(reps);
  }
  if (want("setup")) {
    std::cerr << "bench: setup to the first step\n";
    j["setup"] = setup_table(a.quick ? std::vector<int>{10000} : std::vector<int>{10000, 100000, 1000000});
  }
  if (want("plan")) {
    std::cerr << "bench: run plan\n";
    j["plan_speedup"] = plan_speedup(data_path("scenes/paper_wave.toml"), reps);
  }
  if (want("tradeoffs")) {
    std::cerr << "bench: time step against error\n";
    j["tradeoffs"]["dt_fraction"] = dt_tradeoff(a.out, a.quick ? 1 : 3);
    std::cerr << "bench: sample size against boundary effect\n";
    j["tradeoffs"]["sample_size"] = size_tradeoff(a.out, 1);
    std::cerr << "bench: loading rate against strength error\n";
    j["tradeoffs"]["loading_rate"] = rate_tradeoff(a.out);
  }
  if (want("continuum")) {
    std::cerr << "bench: continuum kernel and mesh\n";
    nlohmann::json mesh;
    j["continuum_kernel"] = continuum_bench(a.out, a.quick, mesh);
    j["tradeoffs"]["continuum_mesh"] = mesh;
  }
  if (want("static")) {
    std::cerr << "bench: static path on the large Griffith samples\n";
    j["static_path"] = a.quick ? static_path_bench({0, 1}, 1) : static_path_bench({1, 2, 4}, 4);
  }
  j["threads_available"] = threads::max_threads();
  return j;
}

}  // namespace granlab::bench
