// `granlab demo`: the whole pipeline on the shipped data, in order.
//   1. the paper's sample and Table 1 (Figs. 2-4)
//   2. wave tests on several packings of the same recipe (seeds) -> CSV
//   3. Ceres fit of nu, E/rho, E with standard errors -> the law file
//   4. the continuum solver on the same block with the fitted law (P and S)
//   5. DEM against continuum: speeds and the six region histories overlaid, a report
//   6. the end-to-end check where the law was not fitted (compare.h) -> compare/
#pragma once
#include <string>

namespace granlab::compare {

struct DemoOptions {
  std::string out = "out/demo";
};

// Runs the pipeline, writes its outputs under opt.out (report.md, summary.json, table1.json,
// figures, elastic_waves.csv, law.json, overlays, compare/) and returns the report (what the
// command prints). Progress, and at the end the list of outputs, on stderr.
std::string run_demo(const DemoOptions& opt);

}  // namespace granlab::compare
