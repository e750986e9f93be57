#include "lab/table1_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>

#include <nlopt.hpp>

#include "core/errors.h"

namespace granlab::lab {

namespace {

std::string real_set(const char* key, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s=%.17g", key, v);
  return buf;
}

struct FitContext {
  const Table1Recipe* recipe;
  const Table1FitOptions* opt;
  nlopt::opt* nl;
  bool progress;
  int evaluations = 0;
  double best = HUGE_VAL;
  std::vector<double> best_x;
  std::exception_ptr error;
};

double E_of(const Table1FitOptions& o, double u) { return o.E_min_Pa * std::pow(o.E_max_Pa / o.E_min_Pa, u); }
double alpha_of(const Table1FitOptions& o, double u) { return o.alpha_min + u * (o.alpha_max - o.alpha_min); }

Table1Recipe with_bond(const Table1Recipe& r, double E_Pa, double alpha) {
  Table1Recipe out = r;
  out.sets.push_back(real_set("bond.E_Pa", E_Pa));
  out.sets.push_back(real_set("bond.alpha", alpha));
  return out;
}

// F = sum over the fitted tests of ln^2(<c_l> / c_l paper) + ln^2(<c_s> / c_s paper).
double objective_of(const std::vector<Table1Case>& cases) {
  double f = 0;
  for (const auto& c : cases) {
    f += std::pow(std::log(mean_se(c.c_l_m_s).mean / c.paper_c_l_m_s), 2);
    f += std::pow(std::log(mean_se(c.c_s_m_s).mean / c.paper_c_s_m_s), 2);
  }
  return f;
}

double fit_objective(unsigned, const double* u, double*, void* data) {
  auto* c = static_cast<FitContext*>(data);
  try {
    const double E = E_of(*c->opt, std::clamp(u[0], 0.0, 1.0)), alpha = alpha_of(*c->opt, std::clamp(u[1], 0.0, 1.0));
    const double f = objective_of(run_table1_cases(with_bond(*c->recipe, E, alpha), c->opt->fit_tests, false));
    if (!std::isfinite(f)) throw ResultError("table1 fit: the objective is not finite at E_b " + std::to_string(E) +
                                             " Pa, alpha " + std::to_string(alpha));
    ++c->evaluations;
    if (f < c->best) c->best = f, c->best_x = {E, alpha};
    if (c->progress)
      std::fprintf(stderr, "table1 fit: evaluation %d: E_b %.4g Pa, alpha %.4f, objective %.4g (best %.4g)\n",
                   c->evaluations, E, alpha, f, c->best);
    return f;
  } catch (...) {
    c->error = std::current_exception();
    c->nl->force_stop();
    return HUGE_VAL;
  }
}

}  // namespace

Table1Fit fit_table1(const Table1Recipe& recipe, const Table1FitOptions& opt, bool progress) {
  for (const auto& s : recipe.sets) {
    const std::string key = s.substr(0, s.find('='));
    if (key == "bond.E_Pa" || key == "bond.alpha")
      throw InputError("table1 --fit: --set " + s + ": the fit chooses " + key + "; allowed: any other key");
  }
  // Every test's scene on every seed is read before the first run: a bad recipe stops here.
  check_table1_recipe(with_bond(recipe, opt.E_start_Pa, opt.alpha_start));
  nlopt::srand(1);
  nlopt::opt nl(nlopt::LN_SBPLX, 2);
  nl.set_lower_bounds({0.0, 0.0});
  nl.set_upper_bounds({1.0, 1.0});
  nl.set_maxeval(opt.max_evaluations);
  nl.set_initial_step({0.05, 0.15});
  nl.set_xtol_abs(1e-4);
  FitContext ctx{&recipe, &opt, &nl, progress, 0, HUGE_VAL, {}, nullptr};
  nl.set_min_objective(fit_objective, &ctx);
  std::vector<double> u = {std::log(opt.E_start_Pa / opt.E_min_Pa) / std::log(opt.E_max_Pa / opt.E_min_Pa),
                           (opt.alpha_start - opt.alpha_min) / (opt.alpha_max - opt.alpha_min)};
  double f = 0;
  try {
    nl.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  if (ctx.best_x.empty()) throw ResultError("table1 fit: no evaluation finished");
  Table1Fit out;
  out.E_b_Pa = ctx.best_x[0];
  out.alpha = ctx.best_x[1];
  out.objective = ctx.best;
  out.evaluations = ctx.evaluations;
  if (progress) std::cerr << "table1 fit: all six tests at the fitted parameters\n";
  out.cases = run_table1_cases(with_bond(recipe, out.E_b_Pa, out.alpha), {}, progress);
  return out;
}

nlohmann::json table1_fit_json(const Table1Fit& f, const Table1FitOptions& opt) {
  return {{"fitted_tests", opt.fit_tests},
          {"objective", "sum over the fitted tests of ln^2(mean c / paper c), c_l and c_s"},
          {"E_b_Pa", f.E_b_Pa},
          {"alpha", f.alpha},
          {"objective_value", f.objective},
          {"evaluations", f.evaluations},
          {"stopped", f.evaluations >= opt.max_evaluations ? "evaluation budget reached" : "parameter tolerance reached"},
          {"cases", table1_cases_json(f.cases, opt.tolerance, false)}};
}

}  // namespace granlab::lab
