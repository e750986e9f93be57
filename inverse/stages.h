// What an inverse study runs after its answer is chosen (inverse.h):
//  - the verification: the answer's parameters on fresh seeds (verify_seeds, or
//    kDefaultVerifySeeds), the wave laboratory per seed and, with a K_Ic target, the Griffith
//    laboratory rerun and refitted at the derived bond toughness (nothing derived: a real rerun);
//  - the Table 1 predictions: the paper's tests 1-6 from the fitted parameters, each changing
//    only what the paper changes relative to test 1.
#pragma once
#include <array>
#include <vector>

#include <nlohmann/json.hpp>

#include "inverse/inverse.h"
#include "inverse/study.h"

namespace granlab::inverse {

// The verification's seeds when the study names none: clear of the training seeds 1..packings
// of a small study.
constexpr std::array<int, 3> kDefaultVerifySeeds = {11, 12, 13};

// The paper's bond modulus of test 1 (docs/physics.md section 6.1: 2920 MPa is 14.6 % of E_b).
constexpr double kPaperBondModulusPa = 20e9;

// The best parameters on `seeds` (empty: kDefaultVerifySeeds): per-seed outputs, their mean,
// each target with the spread over the seeds and the standard error of the mean, and the
// Griffith laboratory's rerun with a K_Ic target. The seeds run as `threads` says.
nlohmann::json verify(const Study& s, const Evaluation& best, std::vector<int> seeds,
                      const ensemble::Options& threads = {});

// Table 1 tests 1-6 from the fitted parameters. Test 1 is the fit itself. A case that sets a
// key the study fitted (E_b; the bonding gap when free) keeps the paper's ratio to its test-1
// value: "1/2 E_b" is half the fitted E_b, not 10 GPa.
nlohmann::json predict_table1(const Study& s, const Evaluation& best, const ensemble::Options& threads = {});

}  // namespace granlab::inverse
