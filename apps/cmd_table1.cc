// granlab table1 [--scene FILE] [--set KEY=VALUE ...] [--packings N] [--fit test1|all | --scan FILE]
//                [--out DIR] [--json]
// The six cases of the paper's Table 1 on the paper's sample, side by side with the paper.
// Each case is the baseline scene with the overrides listed in data/paper/table1.json; with
// --packings, over that many deposition seeds of the recipe (lab/table1_ensemble.h), with
// --fit, E_b and alpha fitted first (lab/table1_fit.h), with --scan, a scan of recipes
// (lab/table1_scan.h).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <algorithm>
#include <memory>
#include <vector>

#include "apps/commands.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/result_check.h"
#include "lab/table1.h"
#include "lab/table1_ensemble.h"
#include "lab/table1_fit.h"
#include "lab/table1_scan.h"

namespace granlab::app {

namespace {

struct Table1Args {
  std::string scene = lab::paper_table1_scene();
  std::string out;
  bool json = false;
  std::vector<std::string> sets;
  int packings = 0;  // 0: the single-packing report
  int first_seed = 1;
  std::string fit, scan;
  int max_evaluations = 40;
};

void print_ensemble(const nlohmann::json& cases) {
  std::fprintf(stderr, "%-4s %-44s %15s %15s %13s %13s   (mean +- se over the packings; paper)\n", "test", "",
               "c_l", "c_s", "c_s/c_l", "bonds");
  auto cell = [](const nlohmann::json& r, const char* fmt) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, r["mean"].get<double>(), r["se"].get<double>(), r["paper"].get<double>());
    return std::string(buf);
  };
  for (const auto& c : cases)
    std::fprintf(stderr, "%-4d %-44s %s %s %s %s\n", c["test"].get<int>(), c["description"].get<std::string>().c_str(),
                 cell(c["c_l_m_s"], "%5.0f+-%3.0f %4.0f").c_str(), cell(c["c_s_m_s"], "%5.0f+-%3.0f %4.0f").c_str(),
                 cell(c["c_s_over_c_l"], "%.3f+-%.3f %.3f").c_str(), cell(c["n_bonds"], "%4.0f+-%2.0f %3.0f").c_str());
}

nlohmann::json run_ensemble(const Table1Args& a) {
  lab::Table1Recipe r{a.scene, a.sets, std::max(1, a.packings), a.first_seed};
  if (a.fit.empty()) {
    nlohmann::json cases = lab::table1_cases_json(lab::run_table1_cases(r, {}, true), 0.05, true);
    print_ensemble(cases);
    return {{"scene", a.scene}, {"set", a.sets}, {"packings", r.packings}, {"first_seed", r.first_seed},
            {"cases", cases}};
  }
  lab::Table1FitOptions o;
  if (a.fit == "all") o.fit_tests = {1, 2, 3, 4, 5, 6};
  o.max_evaluations = a.max_evaluations;
  const lab::Table1Fit f = lab::fit_table1(r, o, true);
  nlohmann::json j = lab::table1_fit_json(f, o);
  std::fprintf(stderr, "fitted to test%s %s: E_b %.4g Pa, alpha %.4f (%d evaluations)\n", a.fit == "all" ? "s" : "",
               a.fit == "all" ? "1-6" : "1", f.E_b_Pa, f.alpha, f.evaluations);
  print_ensemble(j["cases"]);
  return {{"scene", a.scene}, {"set", a.sets}, {"packings", r.packings}, {"first_seed", r.first_seed}, {"fit", j}};
}

void print_table(const nlohmann::json& t) {
  std::fprintf(stderr, "%-4s %-32s %7s %7s %6s %9s | %9s %9s %6s %9s | %6s %6s | %7s %7s\n", "test", "", "c_l", "c_s",
               "nu", "E/rho", "paper c_l", "paper c_s", "nu", "E/rho", "bonds", "paper", "phys cl", "phys cs");
  for (const auto& c : t["cases"]) {
    const auto& pc = c["estimators"]["paper_convention"];
    const auto& p = c["paper"];
    std::fprintf(stderr, "%-4d %-32s %7.0f %7.0f %6.3f %9.3g | %9.0f %9.0f %6.3f %9.3g | %6d %6d | %7.0f %7.0f\n",
                 c["test"].get<int>(), c["description"].get<std::string>().c_str(), pc["c_l_m_s"].get<double>(),
                 pc["c_s_m_s"].get<double>(), pc["nu"].get<double>(), pc["E_over_rho_m2_s2"].get<double>(),
                 p["c_l_m_s"].get<double>(), p["c_s_m_s"].get<double>(), p["nu"].get<double>(),
                 p["E_over_rho_m2_s2"].get<double>(), c["n_bonds"].get<int>(), p["n_bonds"].get<int>(),
                 c["c_l_m_s"].get<double>(), c["c_s_m_s"].get<double>());
  }
  std::fprintf(stderr,
               "left block: the paper's convention (cycle counting, c = 2 L cycles / time), compared like with like;\n"
               "'phys': physical travel speeds (arrival regression), which the macroscopic constants use.\n");
}

}  // namespace

void register_table1(CLI::App& app) {
  auto a = std::make_shared<Table1Args>();
  auto* cmd = app.add_subcommand("table1", "The six cases of the paper's Table 1, side by side with the paper");
  cmd->add_option("--scene", a->scene, "baseline scene (default: data/scenes/paper_wave.toml)");
  cmd->add_option("--out", a->out, "directory for the figures (Figs. 2-4 of test 1)");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->add_option("--set", a->sets, "KEY=VALUE override of the recipe or the bond, applied to every test (repeatable)");
  cmd->add_option("--packings", a->packings, "judge the recipe over this many deposition seeds (mean +- se)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--first-seed", a->first_seed, "first deposition seed of the packings (default 1)")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--fit", a->fit, "fit E_b and alpha to test 1 (then 2-6 are predictions) or to all six")
      ->check(CLI::IsMember({"test1", "all"}));
  cmd->add_option("--max-evaluations", a->max_evaluations, "budget of the fit (default 40)")->check(CLI::Range(2, 10000));
  cmd->add_option("--scan", a->scan, "scan the recipes of a scan file (lab/table1_scan.h); results into --out");
  cmd->callback([a] {
    if (!a->out.empty()) output::check_dir("--out", a->out, {a->scene, a->scan});
    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::json t;
    if (!a->scan.empty()) {
      if (!a->fit.empty() || a->packings || !a->sets.empty())
        throw InputError("table1 --scan: the scan file sets the packings and the recipes; allowed with --scan: --out, --json");
      t = lab::run_table1_scan(lab::load_table1_scan(a->scan), a->out, true);
    } else if (a->packings || !a->fit.empty() || !a->sets.empty()) {
      t = run_ensemble(*a);
    } else {
      t = lab::run_table1(a->scene, a->out, true);
    }
    t["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result::check_finite(t, "table1");
    if (a->json) std::cout << t.dump(2) << "\n";
    else if (t.contains("cases") && !t.contains("packings")) print_table(t);
    std::cerr << "table1: " << t["wall_s"].get<double>() << " s\n";
  });
}

}  // namespace granlab::app
