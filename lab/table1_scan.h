// A scan of sample recipes against the three findings of Table 1 that E_b and alpha cannot
// move (docs/physics.md section 6.1.6), each recipe judged over its packings:
//     ratio      <c_s / c_l> of test 1                      (paper 830 / 1480 = 0.561)
//     gap gain   <c_l>(test 3) / <c_l>(test 2): the wider bonding gap at equal E_b
//                                                           (paper 1430 / 1050 = 1.362)
//     bonds      <n_bonds> of tests 1 and 3                 (paper 397 and 480)
// with the crack effect <c_l>(test 4) / <c_l>(test 3) reported beside them (paper 0.811), and
// test 1's c_s / c_l read by the arrival and the spectrum estimators too.
// The recipes on the Pareto front of the three relative misses
//     |ratio / 0.561 - 1|, |gap gain / 1.362 - 1|, max(|n_1 / 397 - 1|, |n_3 / 480 - 1|)
// are marked: no other recipe of the scan is as close on all three and closer on one.
//
// Scan file (TOML):
//     title = "..."
//     scene = "../scenes/paper_wave.toml"     # relative to the scan file
//     packings = 20                            # seeds 1..packings per recipe
//     fixed = ["bond.E_Pa=6.54e9"]             # applied to every recipe
//     [grid]                                   # optional: every combination of the values
//     "sample.deposit.friction" = [0.3, 1.0]
//     [[recipe]]                               # optional: recipes listed one by one
//     name = "dense"  set = ["sample.deposit.friction=0.65"]
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/table1_ensemble.h"

namespace granlab::lab {

struct ScanRecipe {
  std::string name;
  std::vector<std::string> sets;
};

struct Table1Scan {
  std::string path, title, scene;
  int packings = 20;
  std::vector<std::string> fixed;
  std::vector<ScanRecipe> recipes;
};

// Reads and validates the scan file; every recipe's scenes are read, none is run.
Table1Scan load_table1_scan(const std::string& path);

struct RecipeReading {
  MeanSe ratio, gap_gain, crack_effect, bonds_1, bonds_3;
  MeanSe ratio_arrival, ratio_spectrum;  // test 1's c_s / c_l read by arrival and by spectrum
  double miss_ratio = 0, miss_gap = 0, miss_bonds = 0;
  bool pareto = false;
};

// Marks the non-dominated readings (minimising the three misses).
void mark_pareto(std::vector<RecipeReading>& r);

// Tests 1-4 of every recipe; the JSON per recipe, and table1_scan.csv, table1_scan.json,
// table1_pareto.png and table1_tradeoff.png in out_dir (written once every recipe has run).
nlohmann::json run_table1_scan(const Table1Scan& s, const std::string& out_dir, bool progress);

}  // namespace granlab::lab
