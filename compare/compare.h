// The DEM-against-continuum end-to-end check (docs/physics.md section 7), as functions
// returning JSON so that `granlab compare` and `granlab demo` share them.
//
// A check is only worth something where the law was not fitted:
//   1. fits: E, nu on the paper's wave sample (several seeds); the square array's
//      orthotropic constants from its lattice (long-wave homogenisation of its bonds),
//      cross-checked against DEM tests of its own uncracked samples; K_Ic and a0 on the
//      large Griffith sample only (flat cracks, Feddersen width correction);
//   2. predictions: (a) the same wave test, region by region; (b) experiments the law never
//      saw: the quasi-static uniaxial stiffness of the wave sample, and a wave test on a
//      twice-as-tall sample; (c) the strength of the paper's 8 x 59 array against crack length.
//
// The parts, each a file: wave_fit.h (step 1, the laws), wave_check.h (the wave tests),
// static_check.h (the stiffness), strength_check.h (the square array and its strengths),
// report.cc (the Markdown report).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::compare {

struct CompareOptions {
  std::string out = "out/compare";
  int seeds = 3;                       // packings for the E, nu fit
  std::vector<int> large_cracks = {1, 2, 3, 4, 6, 9, 13, 18, 25};  // large-sample sweep (N)
  int paper_max_crack = 25;            // 8 x 59 sweep N = 1..this
  bool reuse_large = false;            // read out/griffith_large_flat.csv if it is there
  bool large_continuum = true;         // continuum on the large geometry too (slowest part)
  bool griffith = true;                // the square array's laws and strengths (steps 5-6)
  // The wave sample of steps 1-4 is the deposit with its rough free surface cut off
  // (sample.deposit.trim, dem/trim.h). Untrimmed, the turned sample's grips and base reach
  // into the surface's column and the across-the-deposition tests contradict each other
  // (docs/studies/end_to_end.md); every check of one report runs on this one sample, so the
  // fits, the wave tests, the tall samples and both static tests share the cut. A
  // sample.deposit.trim in `sets` wins.
  std::string trim = "top";
  std::vector<std::string> sets;       // overrides of the wave sample's scene (steps 1-4), key=value
};

// The bounds of --seeds and --paper-max-crack (the command line's parser holds them too).
constexpr int kMaxSeeds = 20;
constexpr int kMaxPaperCrack = 57;

// Every option in range and the output folder writable, before any work; InputError names
// the option as the command line spells it.
void check_options(const CompareOptions& opt);

// The overrides steps 1-4 apply to the wave sample's scene: opt.trim, then opt.sets (a later
// override wins, so the user's own trim does).
std::vector<std::string> sample_sets(const CompareOptions& opt);

// The trim the wave sample of steps 1-4 is cut with (none | top | bulk): compare.json's
// "sample_trim". Reads the scene with sample_sets(opt), so a bad --set throws InputError here.
std::string sample_trim(const CompareOptions& opt);

// The large-sample sweep named by an option ("1:4,6,9", lab/crack_list.h): each crack within
// the large sample compare sweeps, and at least the 3 lengths the K_Ic, a0 fit needs.
std::vector<int> parse_large_cracks(const std::string& option, const std::string& list);

// Runs everything, writes PNGs, law files, compare.json and report.md under opt.out, and
// returns the JSON of docs/cli.md (`granlab compare --json`) plus details. Progress on stderr.
nlohmann::json run_compare(const CompareOptions& opt);

// The Markdown report of a run_compare result.
std::string compare_report(const nlohmann::json& j);

}  // namespace granlab::compare
