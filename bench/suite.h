// The benchmark suite behind `granlab bench` (docs/cli.md): kernel timings, the setup of a
// large sample, the run plan's saving, the trade-off curves and the continuum kernel, as one JSON object. Progress on stderr.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace granlab::bench {

struct SuiteOptions {
  bool quick = false;  // small sizes and single repetitions (a smoke run)
  std::string out;     // folder for the trade-off plots (empty: none)
  std::string only;    // one part: kernel, setup, plan, tradeoffs, continuum or static (empty: all)
};

nlohmann::json run_suite(const SuiteOptions& o);

}  // namespace granlab::bench
