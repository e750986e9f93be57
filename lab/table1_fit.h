// The bond modulus and half-width of a Table 1 recipe fitted to the paper's speeds over the
// recipe's packings (docs/physics.md section 6.1.6): to test 1 alone, with tests 2-6 then
// predictions, or to all six tests at once. The objective is the sum of squared log ratios
//     F(E_b, alpha) = sum_tests sum_{c_l, c_s} ln^2( <c>_packings / c_paper ),
// minimised by NLopt's Subplex over (log E_b, alpha) in the unit box. The bond counts are the
// recipe's and do not enter: neither E_b nor alpha changes which pairs are bonded.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/table1_ensemble.h"

namespace granlab::lab {

struct Table1FitOptions {
  std::vector<int> fit_tests = {1};          // the tests in the objective
  double E_min_Pa = 1e9, E_max_Pa = 4e10;    // search box (log in E_b)
  double alpha_min = 0.25, alpha_max = 1.0;
  double E_start_Pa = 6.5e9, alpha_start = 0.6;
  int max_evaluations = 40;
  double tolerance = 0.05;                   // the report's "within" flag
};

struct Table1Fit {
  double E_b_Pa = 0, alpha = 0, objective = 0;
  int evaluations = 0;
  std::vector<Table1Case> cases;             // all six tests at the fitted parameters
};

// recipe.sets must not set bond.E_Pa or bond.alpha (the fit sets them).
Table1Fit fit_table1(const Table1Recipe& recipe, const Table1FitOptions& opt, bool progress);
nlohmann::json table1_fit_json(const Table1Fit& f, const Table1FitOptions& opt);

}  // namespace granlab::lab
