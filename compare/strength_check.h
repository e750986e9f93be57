// Steps 5-6 of the end-to-end check: the square array. Its orthotropic constants from its
// lattice (long-wave homogenisation of its bonds), cross-checked against DEM tests of its own
// uncracked samples; K_Ic and a0 from flat cracks in the large Griffith sample only; then the
// strength of the paper's 8 x 59 array against crack length, which no law was fitted to, by
// the Griffith law with a0 and by the point-stress law.
#pragma once
#include <cmath>

#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "core/law.h"

namespace granlab::compare {

// The largest relative strength errors on the 8 x 59 array (NaN: not computed).
struct StrengthAgreement {
  double paper_flat_N_ge_6_max_abs = NAN;  // Griffith law with a0, N >= 6
  double point_stress_max_abs = NAN;       // point-stress law, N = 6, 13, 25
};

// Puts "lattice_checks", "laws.lattice", "point_stress_law" and "griffith" into j, writes
// griffith_large_flat.csv, law_lattice.json and the strength plots under opt.out. The
// lattice law takes its version and date from `wave_law`'s provenance.
StrengthAgreement compare_strength(const CompareOptions& opt, const Law& wave_law, nlohmann::json& j);

}  // namespace granlab::compare
