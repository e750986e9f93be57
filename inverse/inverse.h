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
//
// Noise and the validation stage (issue 5, study 2): the deposition is chaotic (a 1-ulp change
// of a deposition setting gives another packing), so each evaluation's mean over the training
// seeds 1..packings is an independent draw around the recipe's expectation, and the minimum of
// ~50 such draws is biased towards lucky ones (the winner's curse): the best training point meets
// the targets on its own seeds and misses them on fresh ones. With validate_candidates = K the
// study therefore (1) keeps the optimiser on the training seeds, (2) re-evaluates the K best
// distinct training candidates on a disjoint seed block (validation_seed_offset + 1 ..
// + validation_packings, at least as many packings), (3) returns the candidate with the best
// validation objective, and (4) calls the targets reached only if they are reached on the
// validation seeds. With stop_when_reached, a new training best within the tolerances is
// validated at once and the search stops only if it holds there too. Every evaluation, training
// or validation, records the standard error of its mean over the packings, and is cached and
// logged with its seed block, so a resumed study replays both stages. The validation objective
// of the chosen candidate is itself the minimum of K draws (a smaller curse than the training
// one); an independent verification on a third block (verify_seeds) measures what is left.
#pragma once
#include <array>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "inverse/study.h"

namespace granlab::inverse {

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
  kPorosityBulk,    // porosity inside a window clear of the walls, floor and free surface (dem/porosity.h)
  kNumOutputs
};
using Outputs = std::array<double, kNumOutputs>;
const std::array<const char*, kNumOutputs>& output_names();

// Scene values of the free parameters (in the study's order) -> outputs averaged over packings.
using Model = std::function<Outputs(const std::vector<double>& x)>;
// One packing: scene values and a deposition seed -> that packing's outputs. The objective
// averages it over a seed block and records the standard error of the mean.
using PackingModel = std::function<Outputs(const std::vector<double>& x, int seed)>;

// Which seeds an evaluation averaged: first, first + 1, ..., first + count - 1.
struct SeedBlock {
  int first = 1, count = 1;
  bool operator<(const SeedBlock& o) const { return first != o.first ? first < o.first : count < o.count; }
  bool operator==(const SeedBlock& o) const { return first == o.first && count == o.count; }
};
SeedBlock training_seeds(const Study& s);    // 1..packings
SeedBlock validation_seeds(const Study& s);  // validation_seed_offset + 1 .. + validation_packings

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
// The DEM model of a study, one packing at a time (evaluate_study on {seed}).
PackingModel wave_lab_model(const Study& s);

double output_for(const Target& t, const Outputs& y);
double relative_error(const Target& t, const Outputs& y);
double objective_of(const Study& s, const Outputs& y);
// Every target that has a tolerance is within it (and at least one has one).
bool targets_reached(const Study& s, const Outputs& y);

enum class Stage : int { kTraining = 0, kValidation = 1 };
const char* stage_name(Stage s);

// Standard errors (over packings) of the targets' outputs, in the targets' units.
double standard_error_for(const Target& t, const Outputs& se);

struct Evaluation {
  std::vector<double> x;  // scene values
  Outputs y{};            // mean over the packings of `seeds`
  // Standard error of that mean over the packings (sample sd / sqrt(count)); 0 for an output
  // every packing gives alike (the derived K_Ic); NaN when unknown (a mean-only Model, logs
  // written before the validation stage, a single packing).
  Outputs se{};
  double objective = 0;
  double wall_s = 0;
  Stage stage = Stage::kTraining;
  SeedBlock seeds;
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
  // A mean-only model (seeds are the model's business; no standard errors, no validation).
  Objective(const Study& study, Model model, std::string log_path = "", bool fresh = false,
            bool progress = false);
  // A per-packing model: training evaluations average it over training_seeds(study),
  // validation ones over validation_seeds(study).
  Objective(const Study& study, PackingModel model, std::string log_path = "", bool fresh = false,
            bool progress = false);

  // The training objective (what NLopt minimises).
  double operator()(const std::vector<double>& x);
  // The same point on the validation seeds (cached and logged as a validation evaluation).
  // Throws std::logic_error for a mean-only model.
  Evaluation validate(const std::vector<double>& x);
  bool can_validate() const { return bool(packing_model_); }
  // The training evaluations NLopt asked for in this study (cached or run), best first, at
  // most k, distinct: no two closer than kCandidateSeparation in every unit-box coordinate.
  std::vector<Evaluation> best_candidates(std::size_t k) const;

  const Study& study() const { return study_; }
  int calls() const { return calls_; }
  int runs() const { return runs_; }
  int cache_hits() const { return cache_hits_; }
  int resumed() const { return resumed_; }      // evaluations read back from the log
  int validation_calls() const { return validation_calls_; }
  int validation_runs() const { return validation_runs_; }
  int validation_cache_hits() const { return validation_cache_hits_; }
  const std::vector<Evaluation>& evaluations() const { return evals_; }
  // The best evaluation NLopt has asked for in this study (cached or run); throws if none.
  const Evaluation& best() const;

 private:
  using Key = std::tuple<int, int, int, std::vector<double>>;  // stage, first seed, count, x
  static Key key_of(Stage stage, const SeedBlock& b, const std::vector<double>& x) {
    return {int(stage), b.first, b.count, x};
  }
  void resume();
  // Cached or run; `cached` says which.
  std::size_t evaluate(const std::vector<double>& x, Stage stage, bool& cached);
  void print(const char* what, const Evaluation& e, bool cached) const;

  Study study_;
  Model model_;
  PackingModel packing_model_;
  std::string log_path_, fingerprint_;
  bool progress_;
  std::vector<Evaluation> evals_;
  std::map<Key, std::size_t> cache_;
  std::vector<std::size_t> asked_;  // training evaluations asked for in this study, in order
  int calls_ = 0, runs_ = 0, cache_hits_ = 0, resumed_ = 0;
  int validation_calls_ = 0, validation_runs_ = 0, validation_cache_hits_ = 0;
  std::ptrdiff_t best_ = -1;
};

// What identifies a log as belonging to a study: everything that changes y(x) (the scene
// file's path and hash, the fixed overrides, packings, the free keys in order), not the
// bounds, weights or algorithm, so a study may be re-steered and still reuse its log.
std::string study_fingerprint(const Study& s);

// Candidates of the validation stage closer than this in every unit-box coordinate are one.
constexpr double kCandidateSeparation = 1e-3;

// One candidate of the validation stage: its training and its validation evaluation.
struct Candidate {
  Evaluation training, validation;
};

// The validation stage alone: the k best distinct training candidates asked for so far, each
// on the validation seeds; `chosen` has the smallest validation objective (the first, in
// training order, on a tie). Throws std::logic_error with no candidate or a mean-only model.
struct Validation {
  std::vector<Candidate> candidates;  // in training order (best first)
  std::size_t chosen = 0;
};
Validation run_validation(Objective& objective, std::size_t k);

struct StudyResult {
  // The answer: without validation the best training evaluation; with it the candidate with
  // the best validation objective (its training evaluation; its validation one is `validation`).
  Evaluation best;
  bool validated = false;        // the validation stage ran
  Evaluation validation;         // best's evaluation on the validation seeds (when validated)
  std::vector<Candidate> candidates;  // the validated candidates, in training order (best first)
  bool reached = false;          // on the validation seeds when validated, else on the training ones
  bool reached_on_training = false;
  std::string stop_reason;
  int calls = 0, runs = 0, cache_hits = 0, resumed = 0;
  int validation_calls = 0, validation_runs = 0, validation_cache_hits = 0;
  double wall_s = 0;
};

// Runs NLopt on the objective (the study's algorithm, start, bounds, budget), then the
// validation stage when the study asks for it (validate_candidates > 0; needs a PackingModel).
StudyResult run_study(Objective& objective, bool progress = false);

}  // namespace granlab::inverse
