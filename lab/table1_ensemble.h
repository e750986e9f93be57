// The paper's Table 1 over an ensemble of packings of one sample recipe (docs/physics.md
// section 6.1.6): every test on deposition seeds first_seed .. first_seed + packings - 1, the
// readings in the paper's convention (c = 2 L cycles / time), reported as the mean and its
// standard error over the seeds, so that a recipe is judged by what it gives on average and
// not by one chosen packing.
//
// A test's changes are the paper's (data/paper/table1.json) relative to its test 1: "1/2 E_b"
// halves the recipe's bond modulus, whatever it is; the bonding gap (0.5 mm in tests 3 and 4),
// the initial crack and the bond Poisson ratio are the paper's values.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::lab {

struct Table1Recipe {
  std::string scene;              // baseline scene (the paper's sample)
  std::vector<std::string> sets;  // the recipe and the bond parameters, applied to every test
  int packings = 20;
  int first_seed = 1;
};

// Mean and standard error of the mean (sample standard deviation / sqrt(n); 0 for n = 1) over
// the finite values: a packing whose record gives an estimator no reading (NaN: too few
// cycles of a slow wave in the record, docs/physics.md section 6.1.1) is left out and counted,
// n being the packings that gave one. NaN when none did.
struct MeanSe {
  double mean = 0, se = 0;
  int n = 0;
};
MeanSe mean_se(const std::vector<double>& v);

struct Table1Case {
  int test = 0;
  std::string description;
  std::vector<std::string> changes;  // the test's overrides as run
  std::vector<int> seeds;
  std::vector<double> c_l_m_s, c_s_m_s, n_bonds;  // per packing, the paper's convention
  // c_s / c_l per packing read the other two ways (docs/physics.md section 6.1): the arrival
  // regression and the spectrum's 4 L / T.
  std::vector<double> ratio_arrival, ratio_spectrum;
  double paper_c_l_m_s = 0, paper_c_s_m_s = 0, paper_n_bonds = 0;
};

// Reads every test's scene on every seed (no run): an InputError names the test.
void check_table1_recipe(const Table1Recipe& r);

// Runs the listed tests (empty: all six) of the recipe on every packing, side by side on the
// threads. Every scene is read before the first run, so bad input stops before any work.
std::vector<Table1Case> run_table1_cases(const Table1Recipe& r, const std::vector<int>& tests, bool progress);

// Per test: the mean and standard error of c_l, c_s, c_s / c_l and the bond count, their
// relative differences from the paper and whether each is within `tolerance`; with the
// per-packing values when `per_packing`.
nlohmann::json table1_cases_json(const std::vector<Table1Case>& cases, double tolerance, bool per_packing);

}  // namespace granlab::lab
