// The demo's report (report.md) and its list of outputs, written from the runs' JSON so that a
// test can give them made-up results. The report leads with the answer: the law the
// end-to-end check fits through the continuum in the long-wave reading (the law the project
// stands behind, `law.json`) and its checks against tests it never saw; then the paper's
// sample beside Table 1; then the quick plane-wave fit, labelled as what it is.
#pragma once
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace granlab::compare {

struct DemoResults {
  nlohmann::json table1;       // lab::run_table1 (cases[0] is the paper's test 1)
  nlohmann::json plane_law;    // the plane-wave fit's law file (law_plane_wave.json)
  nlohmann::json plane_check;  // DEM against the continuum with it: summary.json's "compare"
  nlohmann::json end_to_end;   // run_compare's result (its law: laws.wave)
  std::size_t packings = 0;    // packings of the plane-wave fit
  double bond_E_Pa = 0;        // E_b of the paper's sample (bond.E_Pa of its scene)
  double paper_E_Pa = 0;       // the paper's E of test 1 (data/paper/table1.json)
  double wall_s = 0;
};

// Test 1's sample modulus E = (E / rho) rho_bulk, in the paper's convention (E / rho from the
// cycle-count speeds, which the paper's 14.6 % of E_b is in) and from the physical (arrival)
// speeds, each also as a fraction of E_b.
struct SampleModulus {
  double paper_convention_E_Pa = 0, paper_convention_over_E_b = 0;
  double physical_E_Pa = 0, physical_over_E_b = 0;
};
SampleModulus sample_modulus(const nlohmann::json& table1_case, double bond_E_Pa);

std::string demo_report(const DemoResults& r);

// What the command prints on stderr at the end: each output in `out` and what it is.
std::string demo_outputs(const std::string& out, double wall_s);

}  // namespace granlab::compare
