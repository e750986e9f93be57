// `granlab table1` as one library call (docs/cli.md), for the command and the Python module
// alike: which of its four reports a request asks for, the checks of its options, and its
// JSON. Without --packings, --fit or --set, the six cases on the baseline's own packing
// (lab/table1.h); with any of them, over the recipe's packings (lab/table1_ensemble.h), E_b
// and alpha fitted first with --fit (lab/table1_fit.h); with --scan, a scan of recipes
// (lab/table1_scan.h).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/table1.h"

namespace granlab::lab {

// The bounds of the options (the command line's parser holds them too).
constexpr int kTable1MaxPackings = 10000;
constexpr int kTable1MaxFirstSeed = 1000000000;
constexpr int kTable1MinEvaluations = 2, kTable1MaxEvaluations = 10000;

struct Table1Request {
  std::string scene = paper_table1_scene();  // the baseline
  std::vector<std::string> sets;  // --set, applied to every test
  std::optional<int> packings;    // not given: one packing (the baseline's own, or seed first_seed)
  int first_seed = 1;
  std::string fit;                // "", "test1" or "all"
  int max_evaluations = 40;
  std::string scan;               // a scan file; takes only out
  std::string out;                // figures; with scan, the scan's table, JSON and figures
};

// Every option in range and the outputs writable, before any work; InputError names the
// option as the command line spells it.
void check_table1_request(const Table1Request& r);

// Checks, runs the report asked for, and returns the JSON of `granlab table1 --json` with its
// wall_s. Progress on stderr.
nlohmann::json run_table1_request(const Table1Request& r, bool progress);

}  // namespace granlab::lab
