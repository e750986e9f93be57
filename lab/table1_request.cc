#include "lab/table1_request.h"

#include <chrono>

#include "core/errors.h"
#include "core/output.h"
#include "lab/table1_ensemble.h"
#include "lab/table1_fit.h"
#include "lab/table1_scan.h"

namespace granlab::lab {

namespace {

nlohmann::json run_ensemble(const Table1Request& a, bool progress) {
  const Table1Recipe r{a.scene, a.sets, a.packings.value_or(1), a.first_seed};
  nlohmann::json j = {{"scene", r.scene}, {"set", a.sets}, {"packings", r.packings}, {"first_seed", r.first_seed}};
  if (a.fit.empty()) {
    j["cases"] = table1_cases_json(run_table1_cases(r, {}, progress), 0.05, true);
    return j;
  }
  Table1FitOptions o;
  if (a.fit == "all") o.fit_tests = {1, 2, 3, 4, 5, 6};
  o.max_evaluations = a.max_evaluations;
  j["fit"] = table1_fit_json(fit_table1(r, o, progress), o);
  return j;
}

}  // namespace

void check_table1_request(const Table1Request& r) {
  if (r.packings) check_option_range("--packings", *r.packings, 1, kTable1MaxPackings);
  check_option_range("--first-seed", r.first_seed, 1, kTable1MaxFirstSeed);
  check_option_range("--max-evaluations", r.max_evaluations, kTable1MinEvaluations, kTable1MaxEvaluations);
  if (!r.fit.empty() && r.fit != "test1" && r.fit != "all")
    throw InputError("--fit: '" + r.fit + "' is not a fit; allowed: \"test1\", \"all\"");
  if (!r.out.empty()) output::check_dir("--out", r.out, {r.scene, r.scan});
  if (!r.scan.empty() && (!r.fit.empty() || r.packings.has_value() || !r.sets.empty()))
    throw InputError(
        "table1 --scan: the scan file sets the packings and the recipes; allowed with --scan: --out, --json");
}

nlohmann::json run_table1_request(const Table1Request& r, bool progress) {
  check_table1_request(r);
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json t;
  if (!r.scan.empty()) t = run_table1_scan(load_table1_scan(r.scan), r.out, progress);
  else if (r.packings.has_value() || !r.fit.empty() || !r.sets.empty()) t = run_ensemble(r, progress);
  else t = run_table1(r.scene, r.out, progress);
  t["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

}  // namespace granlab::lab
