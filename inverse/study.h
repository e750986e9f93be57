// An inverse study: which scene keys are free, within which bounds, which laboratory outputs
// should reach which values, and how NLopt searches.
// A study is plain data read from a TOML file under data/studies/, validated once; every
// error names the file, the key, the value and what is allowed (InputError, exit code 2).
//
// File layout (all keys but `scene`, `[[parameter]]` and `[[target]]` are optional):
//
//     title = "..."
//     scene = "../scenes/paper_wave.toml"   # relative to the study file
//     algorithm = "SBPLX"                    # SBPLX | BOBYQA | COBYLA
//     max_evaluations = 300
//     packings = 1                           # seeds 1..packings, outputs averaged
//     fixed = ["bond.nu=0.18"]               # overrides applied to every evaluation
//     stop_when_reached = true               # stop once every target is within its tolerance
//     initial_step = 0.1                     # in the unit box the optimiser sees
//     start = "given"                        # given | network_model: the optimiser starts
//                                            # where the network model (inverse/network_start.h),
//                                            # corrected by one DEM evaluation at the given
//                                            # start, predicts the targets
//     predict_table1 = false                 # afterwards, run Table 1 tests 2-6 as predictions
//     verify_seeds = [11, 12, 13]            # afterwards, rerun the laboratories on these seeds
//     validate_candidates = 0                # > 0: after the optimiser, re-evaluate the best K
//                                            # distinct candidates on a disjoint seed block and
//                                            # choose by the validation objective (inverse.h)
//     validation_seed_offset = 1000          # validation seeds offset+1 .. offset+validation_packings
//     validation_packings = 10               # default: packings; at least packings
//     [griffith]                             # the Griffith laboratory behind a K_Ic target
//     rows = 40  columns = 81  gap_m = 1e-4  cracks = [6, 10, 16, 25]
//     [[parameter]]  key = "bond.E_Pa"  min = 2e9  max = 2e10  start = 8e9  log = true
//     [[target]]     quantity = "c_l"  convention = "paper"  value = 1480  weight = 1  tolerance = 0.01
#pragma once
#include <string>
#include <vector>

namespace granlab::inverse {

enum class Algorithm { kSbplx, kBobyqa, kCobyla };
const char* algorithm_name(Algorithm a);

// A free scene key; the optimiser sees u in [0, 1], mapped linearly or logarithmically.
struct FreeParameter {
  std::string key;             // dotted scene key, e.g. bond.E_Pa
  double min = 0, max = 0;
  double start = 0;            // default: the (geometric, when log) midpoint
  bool log = false;

  double to_value(double u) const;   // u in [0, 1] -> scene value
  double to_unit(double value) const;
};

// What a target compares. The wave speeds, nu and E come in two conventions (docs/physics.md
// section 6.1): the paper's cycle count c = 2 L cycles / time, and the physical arrival
// speeds; E = (E / rho) rho_bulk in the chosen convention. K_Ic is the Griffith laboratory's
// macroscopic toughness (fit_griffith with a0 and the width correction; laboratories.h).
enum class Quantity { kCl, kCs, kNu, kE, kNBonds, kPorosity, kPorosityBulk, kKIc };
const char* quantity_name(Quantity q);
bool has_convention(Quantity q);

struct Target {
  Quantity quantity = Quantity::kCl;
  bool paper_convention = true;  // only for c_l, c_s, nu, E
  double value = 0;
  double weight = 1;
  double tolerance = -1;         // relative; < 0: none (reported, not required)
};

// The Griffith laboratory run for a K_Ic target (dem/labs/griffith.h): a regular square array of
// rows x columns disks of the scene's radius, the given surface gap, the scene's bond
// material, flat centre cracks of `cracks` severed bonds, static (event-driven) strengths.
struct GriffithLabSettings {
  int rows = 40, columns = 81;
  double gap_m = 1e-4;
  std::vector<int> cracks = {6, 10, 16, 25};
};

struct Study {
  std::string path;              // the study file
  std::string title;
  std::string scene;             // resolved against the study file's folder
  Algorithm algorithm = Algorithm::kSbplx;
  int max_evaluations = 200;
  int packings = 1;
  std::vector<std::string> fixed;
  bool stop_when_reached = true;
  double initial_step = 0.1;
  // start = "network_model": needs a free bond.E_Pa, at most one other free parameter, and
  // targets c_l and c_s, or E and nu, in one convention (checked by load_study).
  bool network_model_start = false;
  bool predict_table1 = false;
  std::vector<int> verify_seeds;  // empty: no verification run unless asked (--verify)
  // The validation stage (inverse.h): 0 = off. The training seeds are 1..packings, the
  // validation seeds validation_seed_offset + 1 .. + validation_packings (disjoint: offset >=
  // packings); verify_seeds may overlap neither block.
  int validate_candidates = 0;
  int validation_seed_offset = 1000;
  int validation_packings = 0;     // resolved to packings when not given
  GriffithLabSettings griffith;
  std::vector<FreeParameter> parameters;
  std::vector<Target> targets;
};

// The first target of this quantity, or nullptr.
const Target* find_target(const Study& s, Quantity q);

// Parses and validates. Scene keys and bounds are checked by loading the scene with each
// bound applied, so a key the scene does not know or a bound it does not accept is an error
// here, before any evaluation runs.
Study load_study(const std::string& path);

}  // namespace granlab::inverse
