// NLopt inverse studies (issue 5): find the free scene parameters x that bring the wave
// laboratory's outputs y(x) to the study's targets t, minimising the weighted relative
// squared error
//
//     f(x) = sum_i w_i ((y_i(x) - t_i) / t_i)^2,
//
// with y(x) the mean over `packings` samples (seeds 1..packings) of the same recipe.
// The optimiser works in the unit box u in [0, 1]^n (study.h maps u to scene values,
// linearly or logarithmically) so one initial step suits every parameter.
//
// Why SBPLX is the default: the bond count is an integer and the packing changes
// discontinuously with deposition settings, so f is piecewise smooth with jumps and noise.
// BOBYQA and COBYLA build quadratic or linear models from few points and are misled by
// jumps; Subplex (Nelder-Mead on low-dimensional subspaces) only compares values, which
// makes it robust to that noise, at the price of more evaluations on a smooth f.
//
// K_Ic (only when the study has a K_Ic target): the Griffith laboratory (dem/griffith.h) on a
// regular square array with the evaluation's bond material, flat cracks of the study's lengths,
// and fit_griffith (with a0 and the finite-width correction). Up to the first new break the
// static network is linear and the growth criterion is K_tip >= K_Ic_b, so every strength,
// and with it the fitted macroscopic K_Ic, is exactly proportional to the bond toughness
// K_Ic_b (a0 does not depend on it). One sweep per set of elastic and geometric bond
// parameters therefore gives k = K_Ic / K_Ic_b, and the bond toughness that meets the target
// is derived, K_Ic_b = target / k: it is not a free parameter of the optimiser, and the K_Ic
// target is met by construction at every evaluation (the verification rerun checks it).
// The strengths are stresses of a network whose stiffness all scales with E_b (G_b = E_b / (2
// (1 + nu_b))), so k does not depend on E_b either: sweeps are cached on (nu_b, alpha, beta,
// radius, gap), and evaluations that change only E_b or the deposition reuse them.
//
// The model is a std::function, so tests (and cheap surrogates) can stand in for the DEM
// behind the same objective, cache and log.
#pragma once
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "calibrate/study.h"

namespace granlab::calibrate {

// What one evaluation records. "paper": the paper's convention (cycle counting,
// c = 2 L cycles / time); "physical": arrival speeds. E = (E / rho) rho_bulk.
enum Output : int {
  kClPaper, kCsPaper, kNuPaper, kEPaper,
  kClPhysical, kCsPhysical, kNuPhysical, kEPhysical,
  kNBonds, kPorosity, kRhoBulk,
  kKIc,             // macroscopic K_Ic (Pa sqrt(m)) with the bond toughness kBondKIc; NaN without a K_Ic target
  kKIcPerBondKIc,   // k = K_Ic / K_Ic_b (dimensionless); NaN without a K_Ic target
  kBondKIc,         // the bond toughness: derived (target / k) in a study, the scene's in a verification
  kA0,              // the fitted intrinsic flaw half-length a0 (m)
  kNumOutputs
};
using Outputs = std::array<double, kNumOutputs>;
const std::array<const char*, kNumOutputs>& output_names();

// Scene values of the free parameters (in the study's order) -> outputs averaged over packings.
using Model = std::function<Outputs(const std::vector<double>& x)>;

// The wave laboratory on `scene` with `sets`, averaged over seeds 1..packings.
Outputs evaluate_wave_lab(const std::string& scene, const std::vector<std::string>& sets, int packings);
// The Griffith laboratory of a study on a scene's bond material and radius: the flat-crack
// strengths at the study's crack lengths and the fit of sigma_c = K_Ic / (F sqrt(pi (a + a0))).
struct GriffithLabResult {
  std::vector<double> half_length_m, strength_Pa;
  double width_m = 0;
  double K_Ic_Pa_sqrt_m = 0, a0_m = 0;
  double bond_K_Ic_Pa_sqrt_m = 0;
  std::vector<std::string> diagnostics;
  double wall_s = 0;
};
GriffithLabResult run_griffith_lab(const std::string& scene, const std::vector<std::string>& sets,
                                   const GriffithLabSettings& g);

// Outputs of the study's laboratories at the scene values x: the wave laboratory averaged over
// `seeds` (seeds 1..packings in a study) and, with a K_Ic target, the Griffith laboratory.
// derive_bond_toughness: K_Ic_b = target / k (the study); false: the scene's K_Ic_b as set
// (the verification, which passes the derived value as a fixed override).
Outputs evaluate_study(const Study& s, const std::vector<double>& x, const std::vector<int>& seeds,
                       bool derive_bond_toughness = true, GriffithLabResult* griffith_out = nullptr);

// The study's fixed overrides plus "key=value" for each free parameter.
std::vector<std::string> overrides_for(const Study& s, const std::vector<double>& x);
// The DEM model of a study.
Model wave_lab_model(const Study& s);

double output_for(const Target& t, const Outputs& y);
double relative_error(const Target& t, const Outputs& y);
double objective_of(const Study& s, const Outputs& y);
// Every target that has a tolerance is within it (and at least one has one).
bool targets_reached(const Study& s, const Outputs& y);

struct Evaluation {
  std::vector<double> x;  // scene values
  Outputs y{};
  double objective = 0;
  double wall_s = 0;
};

// The objective with its cache and its log. The cache is keyed by the exact parameter
// vector: NLopt is deterministic, so a resumed study asks for the same points in the same
// order and each is answered from the cache until the study passes the point where it was
// interrupted. The log (an HDF5 file, rewritten atomically after every new evaluation)
// holds every evaluation that ran.
class Objective {
 public:
  // log_path empty: no log. An existing log with the same fingerprint pre-fills the cache;
  // one with another fingerprint is an InputError (fresh = true overwrites it instead).
  Objective(const Study& study, Model model, std::string log_path = "", bool fresh = false,
            bool progress = false);

  double operator()(const std::vector<double>& x);

  const Study& study() const { return study_; }
  int calls() const { return calls_; }
  int runs() const { return runs_; }
  int cache_hits() const { return cache_hits_; }
  int resumed() const { return resumed_; }      // evaluations read back from the log
  const std::vector<Evaluation>& evaluations() const { return evals_; }
  // The best evaluation NLopt has asked for in this study (cached or run); throws if none.
  const Evaluation& best() const;

 private:
  Study study_;
  Model model_;
  std::string log_path_, fingerprint_;
  bool progress_;
  std::vector<Evaluation> evals_;
  std::map<std::vector<double>, std::size_t> cache_;
  int calls_ = 0, runs_ = 0, cache_hits_ = 0, resumed_ = 0;
  std::ptrdiff_t best_ = -1;
};

// What identifies a log as belonging to a study: everything that changes y(x) (the scene
// file's path and hash, the fixed overrides, packings, the free keys in order), not the
// bounds, weights or algorithm, so a study may be re-steered and still reuse its log.
std::string study_fingerprint(const Study& s);

struct StudyResult {
  Evaluation best;
  bool reached = false;
  std::string stop_reason;
  int calls = 0, runs = 0, cache_hits = 0, resumed = 0;
  double wall_s = 0;
};

// Runs NLopt on the objective (the study's algorithm, start, bounds, budget).
StudyResult run_study(Objective& objective, bool progress = false);

}  // namespace granlab::calibrate
