#include "inverse/inverse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <nlopt.hpp>

#include "core/sha256.h"
#include "core/errors.h"
#include "core/format.h"
#include "ensemble/ensemble.h"
#include "inverse/inverse_log.h"
#include "inverse/packings.h"
#include "inverse/wall_clock.h"

namespace granlab::inverse {

SeedBlock training_seeds(const Study& s) { return {1, s.packings}; }
SeedBlock validation_seeds(const Study& s) {
  return {s.validation_seed_offset + 1, s.validation_packings > 0 ? s.validation_packings : s.packings};
}

const char* stage_name(Stage s) { return s == Stage::kValidation ? "validation" : "training"; }

double standard_error_for(const Target& t, const Outputs& se) { return output_for(t, se); }

double output_for(const Target& t, const Outputs& y) {
  const bool p = t.paper_convention;
  switch (t.quantity) {
    case Quantity::kCl: return y[p ? kClPaper : kClPhysical];
    case Quantity::kCs: return y[p ? kCsPaper : kCsPhysical];
    case Quantity::kNu: return y[p ? kNuPaper : kNuPhysical];
    case Quantity::kE: return y[p ? kEPaper : kEPhysical];
    case Quantity::kNBonds: return y[kNBonds];
    case Quantity::kPorosity: return y[kPorosity];
    case Quantity::kPorosityBulk: return y[kPorosityBulk];
    case Quantity::kKIc: return y[kKIc];
  }
  return 0;
}

double relative_error(const Target& t, const Outputs& y) { return (output_for(t, y) - t.value) / t.value; }

// f = sum_i w_i ((y_i - t_i) / t_i)^2
double objective_of(const Study& s, const Outputs& y) {
  double f = 0;
  for (const auto& t : s.targets) {
    const double e = relative_error(t, y);
    f += t.weight * e * e;
  }
  return std::isfinite(f) ? f : kFailedObjective;
}

bool targets_reached(const Study& s, const Outputs& y) {
  bool any = false;
  for (const auto& t : s.targets) {
    if (t.tolerance < 0) continue;
    any = true;
    if (!(std::abs(relative_error(t, y)) <= t.tolerance)) return false;
  }
  return any;
}

std::string study_fingerprint(const Study& s) {
  std::ostringstream f;
  f << "scene " << std::filesystem::weakly_canonical(s.scene).string() << " sha256 " << sha256_file(s.scene)
    << "\npackings " << s.packings << "\nfixed";
  for (const auto& e : s.fixed) f << " " << e;
  f << "\nfree";
  for (const auto& p : s.parameters) f << " " << p.key;
  if (const Target* t = find_target(s, Quantity::kKIc)) {
    f << "\nK_Ic target " << exact_number(t->value) << " griffith " << s.griffith.rows << "x" << s.griffith.columns
      << " gap " << exact_number(s.griffith.gap_m) << " cracks";
    for (int n : s.griffith.cracks) f << " " << n;
  }
  return f.str();
}

Objective::Objective(const Study& study, Model model, std::string log_path, bool fresh, bool progress)
    : study_(study), model_(std::move(model)), log_path_(std::move(log_path)),
      progress_(progress && ensemble::is_root()) {
  if (log_path_.empty()) return;
  fingerprint_ = study_fingerprint(study_);
  if (!fresh && std::filesystem::exists(log_path_)) resume();
}

Objective::Objective(const Study& study, PackingModel model, std::string log_path, bool fresh, bool progress,
                     ensemble::Options threads)
    : study_(study), packing_model_(std::move(model)), log_path_(std::move(log_path)),
      progress_(progress && ensemble::is_root()), threads_(threads) {
  if (log_path_.empty()) return;
  fingerprint_ = study_fingerprint(study_);
  if (!fresh && std::filesystem::exists(log_path_)) resume();
  // Every rank replays the same cache, or the replicated optimisers would part ways.
  ensemble::require_same(std::to_string(resumed_) + " evaluations of " + fingerprint_,
                         log_path_ + ": the ranks read different logs; allowed: a --log on a file system every rank "
                                     "sees");
}

void Objective::resume() {
  InverseLog log = read_inverse_log(log_path_);
  if (log.fingerprint != fingerprint_)
    throw InputError(log_path_ + ": this log belongs to another study (its fingerprint:\n" + log.fingerprint +
                     "\nthis study's:\n" + fingerprint_ +
                     ")\nallowed: a log of the same scene, fixed overrides, packings and free keys; remove it, pass "
                     "another --log, or --fresh");
  for (auto& e : log.evaluations) {
    if (e.seeds.count <= 0) e.seeds = training_seeds(study_);  // a log from before the validation stage
    e.objective = objective_of(study_, e.y);  // the weights may have changed since
    cache_.emplace(key_of(e.stage, e.seeds, e.x), evals_.size());
    evals_.push_back(std::move(e));
  }
  resumed_ = int(evals_.size());
  if (progress_ && resumed_)
    std::cerr << "inverse: resuming from " << log_path_ << " (" << resumed_ << " evaluations in the cache)\n";
}

std::size_t Objective::evaluate(const std::vector<double>& x, Stage stage, bool& cached) {
  const SeedBlock block = stage == Stage::kValidation ? validation_seeds(study_) : training_seeds(study_);
  if (auto it = cache_.find(key_of(stage, block, x)); it != cache_.end()) {
    cached = true;
    return it->second;
  }
  cached = false;
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation e;
  e.x = x;
  e.stage = stage;
  e.seeds = block;
  e.se.fill(std::nan(""));
  if (packing_model_) {
    average_packings(packing_model_, x, block, e, threads_);
  } else {
    if (stage == Stage::kValidation) throw std::logic_error("inverse: validation needs a per-packing model");
    e.y = model_(x);
  }
  e.wall_s = seconds_since(t0);
  e.objective = objective_of(study_, e.y);
  const std::size_t index = evals_.size();
  cache_.emplace(key_of(stage, block, x), index);
  evals_.push_back(std::move(e));
  if (!log_path_.empty() && ensemble::is_root()) {
    std::vector<std::string> keys;
    for (const auto& p : study_.parameters) keys.push_back(p.key);
    write_inverse_log(log_path_, {fingerprint_, study_.path, keys, evals_});
  }
  return index;
}

void Objective::print(const char* what, const Evaluation& e, bool cached) const {
  if (!progress_) return;
  std::fprintf(stderr, "inverse: %4d %-5s %-5s", e.stage == Stage::kValidation ? validation_calls_ : calls_, what,
               cached ? "cache" : "run");
  for (std::size_t i = 0; i < e.x.size(); ++i)
    std::fprintf(stderr, " %s=%.5g", study_.parameters[i].key.c_str(), e.x[i]);
  std::fprintf(stderr, " |");
  for (const auto& t : study_.targets) {
    std::fprintf(stderr, " %s=%.4g", quantity_name(t.quantity), output_for(t, e.y));
    const double se = standard_error_for(t, e.se);
    if (std::isfinite(se) && se > 0) std::fprintf(stderr, "+-%.2g", se);
  }
  if (cached) std::fprintf(stderr, " | f=%.3e", e.objective);
  else std::fprintf(stderr, " | f=%.3e (%.2f s)", e.objective, e.wall_s);
  std::fprintf(stderr, e.failed ? " FAILED: %s\n" : "%s\n", e.failed ? e.failure.c_str() : "");
}

double Objective::operator()(const std::vector<double>& x) {
  ++calls_;
  bool cached = false;
  const std::size_t index = evaluate(x, Stage::kTraining, cached);
  ++(cached ? cache_hits_ : runs_);
  asked_.push_back(index);
  const Evaluation& e = evals_[index];
  if (best_ < 0 || e.objective < evals_[best_].objective) best_ = std::ptrdiff_t(index);
  print("train", e, cached);
  return e.objective;
}

const Evaluation& Objective::last_asked() const {
  if (asked_.empty()) throw std::logic_error("inverse: no training evaluation asked for yet");
  return evals_[asked_.back()];
}

Evaluation Objective::validate(const std::vector<double>& x) {
  if (!packing_model_) throw std::logic_error("inverse: validation needs a per-packing model");
  ++validation_calls_;
  bool cached = false;
  const std::size_t index = evaluate(x, Stage::kValidation, cached);
  ++(cached ? validation_cache_hits_ : validation_runs_);
  print("valid", evals_[index], cached);
  return evals_[index];
}

std::vector<Evaluation> Objective::best_candidates(std::size_t k) const {
  std::vector<std::size_t> order;
  for (std::size_t i : asked_)
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);  // one per x
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return evals_[a].objective < evals_[b].objective; });
  // Distinct: at least kCandidateSeparation apart (max norm) in the optimiser's unit box, so
  // points SBPLX has converged onto (a few ulps or 1e-5 apart) count as one candidate.
  auto near = [&](const std::vector<double>& a, const std::vector<double>& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::abs(study_.parameters[i].to_unit(a[i]) - study_.parameters[i].to_unit(b[i])) >= kCandidateSeparation)
        return false;
    return true;
  };
  std::vector<Evaluation> out;
  for (std::size_t i = 0; i < order.size() && out.size() < k; ++i) {
    const Evaluation& e = evals_[order[i]];
    if (std::none_of(out.begin(), out.end(), [&](const Evaluation& o) { return near(o.x, e.x); })) out.push_back(e);
  }
  return out;
}

const Evaluation& Objective::best() const {
  if (best_ < 0) throw std::logic_error("inverse: no evaluation yet");
  return evals_[best_];
}

Validation run_validation(Objective& objective, std::size_t k) {
  Validation out;
  for (const Evaluation& c : objective.best_candidates(k)) {
    out.candidates.push_back({c, objective.validate(c.x)});
    if (out.candidates.back().validation.objective < out.candidates[out.chosen].validation.objective)
      out.chosen = out.candidates.size() - 1;
  }
  if (out.candidates.empty()) throw std::logic_error("inverse: no candidate to validate");
  return out;
}

namespace {

nlopt::algorithm nlopt_algorithm(Algorithm a) {
  return a == Algorithm::kBobyqa ? nlopt::LN_BOBYQA : a == Algorithm::kCobyla ? nlopt::LN_COBYLA : nlopt::LN_SBPLX;
}

std::string stop_reason_of(nlopt::result r) {
  return r == nlopt::MAXEVAL_REACHED   ? "evaluation budget reached"
         : r == nlopt::XTOL_REACHED    ? "parameter tolerance reached"
         : r == nlopt::FTOL_REACHED    ? "objective tolerance reached"
         : r == nlopt::STOPVAL_REACHED ? "objective stop value reached"
                                       : "converged (nlopt code " + std::to_string(int(r)) + ")";
}

// What the NLopt callback needs; an exception inside it is kept and rethrown after the
// optimiser returns, since it may not cross NLopt's C code.
struct SearchContext {
  Objective* objective;
  nlopt::opt* opt;
  bool validating;
  std::exception_ptr error;
  bool reached = false;
  std::vector<double> last_checked;  // the last training best checked on the validation seeds
};

// The training objective at the unit-box point u, and the stop_when_reached check.
double search_objective(unsigned m, const double* u, double*, void* data) {
  auto* c = static_cast<SearchContext*>(data);
  const Study& st = c->objective->study();
  std::vector<double> x(m);
  for (unsigned i = 0; i < m; ++i) x[i] = st.parameters[i].to_value(std::min(1.0, std::max(0.0, u[i])));
  try {
    const double v = (*c->objective)(x);
    const Evaluation& best = c->objective->best();
    if (st.stop_when_reached && targets_reached(st, best.y)) {
      // With validation, a training best within the tolerances may be a lucky draw of the
      // training seeds: stop only if it holds on the validation seeds too.
      if (!c->validating) {
        c->reached = true;
        c->opt->force_stop();
      } else if (best.x != c->last_checked) {
        c->last_checked = best.x;  // a copy: validate() may move the evaluations `best` is in
        if (targets_reached(st, c->objective->validate(c->last_checked).y)) {
          c->reached = true;
          c->opt->force_stop();
        }
      }
    }
    return v;
  } catch (...) {
    c->error = std::current_exception();
    c->opt->force_stop();
    return HUGE_VAL;
  }
}

// NLopt on the training objective from the study's start; returns the stop reason.
std::string search(Objective& objective, bool validating, const std::vector<double>& start) {
  const Study& s = objective.study();
  const std::size_t n = s.parameters.size();
  nlopt::srand(1);  // the local algorithms are deterministic; this pins any tie-breaking
  nlopt::opt opt(nlopt_algorithm(s.algorithm), unsigned(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(s.max_evaluations);
  opt.set_initial_step(std::vector<double>(n, s.initial_step));
  opt.set_xtol_abs(1e-6);
  SearchContext ctx{&objective, &opt, validating, nullptr, false, {}};
  opt.set_min_objective(search_objective, &ctx);

  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = s.parameters[i].to_unit(start[i]);
  double fmin = 0;
  std::string reason;
  try {
    reason = stop_reason_of(opt.optimize(u, fmin));
  } catch (const nlopt::forced_stop&) {
    if (ctx.error) std::rethrow_exception(ctx.error);
    reason = validating ? "every target within its tolerance on the validation seeds"
                        : "every target within its tolerance";
  } catch (const nlopt::roundoff_limited&) {
    reason = "round-off limited";
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  return reason;
}

void copy_counts(const Objective& objective, StudyResult& out) {
  out.calls = objective.calls();
  out.runs = objective.runs();
  out.cache_hits = objective.cache_hits();
  out.resumed = objective.resumed();
  out.validation_calls = objective.validation_calls();
  out.validation_runs = objective.validation_runs();
  out.validation_cache_hits = objective.validation_cache_hits();
  for (const auto& e : objective.evaluations()) out.failed += e.failed ? 1 : 0;
}

void print_summary(const StudyResult& out, bool validating) {
  std::cerr << "inverse: " << out.stop_reason << "; " << out.calls << " evaluations (" << out.runs << " run, "
            << out.cache_hits << " from the cache)";
  if (validating)
    std::cerr << ", " << out.validation_calls << " validations (" << out.validation_runs << " run); targets "
              << (out.reached ? "reached" : "NOT reached") << " on the validation seeds";
  if (out.failed) std::cerr << ", " << out.failed << " evaluations FAILED (objective " << kFailedObjective << ")";
  std::cerr << ", " << out.wall_s << " s\n";
}

}  // namespace

StudyResult run_study(Objective& objective, bool progress) {
  const Study& s = objective.study();
  const auto t0 = std::chrono::steady_clock::now();
  const bool validating = s.validate_candidates > 0;
  if (validating && !objective.can_validate())
    throw std::logic_error("inverse: validate_candidates > 0 needs a per-packing model");
  StudyResult out;
  std::vector<double> start;
  for (const auto& p : s.parameters) start.push_back(p.start);
  if (s.network_model_start) {
    out.network_started = true;
    out.network_start = place_network_start(objective);
    start = out.network_start.x;
  }
  out.stop_reason = search(objective, validating, start);
  out.best = objective.best();
  if (validating) {
    // The K best distinct training candidates on the validation seeds; the answer is the one
    // with the best validation objective (the first, in training order, on a tie).
    if (progress)
      std::cerr << "inverse: validating the " << s.validate_candidates << " best candidates on seeds "
                << validation_seeds(s).first << ".." << validation_seeds(s).first + validation_seeds(s).count - 1
                << "\n";
    const Validation v = run_validation(objective, std::size_t(s.validate_candidates));
    out.candidates = v.candidates;
    out.validated = true;
    out.best = v.candidates[v.chosen].training;
    out.validation = v.candidates[v.chosen].validation;
    out.reached = targets_reached(s, out.validation.y);
  } else {
    out.reached = targets_reached(s, out.best.y);
  }
  out.reached_on_training = targets_reached(s, out.best.y);
  copy_counts(objective, out);
  out.wall_s = seconds_since(t0);
  if (progress) print_summary(out, validating);
  return out;
}

}  // namespace granlab::inverse
