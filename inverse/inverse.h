// NLopt inverse studies: find the free scene parameters x that bring the wave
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
// Noise and the validation stage: the deposition is chaotic (a 1-ulp change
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
//
// Failed evaluations: a packing that fails (an unstable run, exit code 3 on its own; a result
// that is not finite; any error) fails its evaluation, which gets the objective
// kFailedObjective (1e30, what a non-finite objective already gave): the optimiser treats the
// point as far worse than any that ran and moves away from it, validation never chooses it
// over a candidate that ran, and the study goes on. The failure is cached and logged with its
// reason (a resumed study replays it without rerunning), and the report counts and lists them.
//
// Under MPI (ensemble/ensemble.h) each evaluation's packings are spread over the ranks and
// every rank runs this same optimiser on the gathered results; only rank 0 writes the log and
// prints, and the numbers are the serial run's bit for bit.
//
// The model is a std::function (laboratories.h), so tests (and cheap surrogates) can stand in
// for the DEM behind the same objective, cache and log.
#pragma once
#include <cstddef>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "ensemble/ensemble.h"
#include "inverse/laboratories.h"
#include "inverse/network_start.h"
#include "inverse/study.h"

namespace granlab::inverse {

// Which seeds an evaluation averaged: first, first + 1, ..., first + count - 1.
struct SeedBlock {
  int first = 1, count = 1;
  bool operator<(const SeedBlock& o) const { return first != o.first ? first < o.first : count < o.count; }
  bool operator==(const SeedBlock& o) const { return first == o.first && count == o.count; }
};
SeedBlock training_seeds(const Study& s);    // 1..packings
SeedBlock validation_seeds(const Study& s);  // validation_seed_offset + 1 .. + validation_packings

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
  // A packing failed (inverse/packings.h): y is NaN, the objective kFailedObjective, and
  // `failure` says which seed and why.
  bool failed = false;
  std::string failure;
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
  // validation ones over validation_seeds(study), the packings run as `threads` says.
  Objective(const Study& study, PackingModel model, std::string log_path = "", bool fresh = false,
            bool progress = false, ensemble::Options threads = {});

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
  // The training evaluation asked for last (cached or run); throws if none.
  const Evaluation& last_asked() const;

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
  ensemble::Options threads_;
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
  int failed = 0;                // evaluations (either stage, resumed ones too) that failed
  bool network_started = false;  // start = "network_model": where it started (network_start.h)
  NetworkStart network_start;
  double wall_s = 0;
};

// Runs NLopt on the objective (the study's algorithm, start, bounds, budget; with start =
// "network_model" from the start place_network_start places, its DEM evaluation counted), then the
// validation stage when the study asks for it (validate_candidates > 0; needs a PackingModel).
StudyResult run_study(Objective& objective, bool progress = false);

}  // namespace granlab::inverse
