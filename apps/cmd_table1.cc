// granlab table1 [--scene FILE] [--set KEY=VALUE ...] [--packings N] [--fit test1|all | --scan FILE]
//                [--out DIR] [--json]
// The six cases of the paper's Table 1 on the paper's sample, side by side with the paper.
// Each case is the baseline scene with the overrides listed in data/paper/table1.json; which
// report the options ask for, and its JSON, is lab/table1_request.h's. Steps: parse, run,
// print the JSON (--json) and the tables on stderr.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "core/result_check.h"
#include "lab/table1_request.h"

namespace granlab::app {

namespace {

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

void print_fit(const nlohmann::json& f, bool all) {
  std::fprintf(stderr, "fitted to test%s %s: E_b %.4g Pa, alpha %.4f (%d evaluations)\n", all ? "s" : "",
               all ? "1-6" : "1", f["E_b_Pa"].get<double>(), f["alpha"].get<double>(), f["evaluations"].get<int>());
  print_ensemble(f["cases"]);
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
  auto a = std::make_shared<lab::Table1Request>();
  auto json = std::make_shared<bool>(false);
  auto packings = std::make_shared<int>(0);
  auto* cmd = app.add_subcommand("table1", "The six cases of the paper's Table 1, side by side with the paper");
  cmd->add_option("--scene", a->scene, "baseline scene (default: data/scenes/paper_wave.toml)");
  cmd->add_option("--out", a->out, "directory for the figures (Figs. 2-4 of test 1)");
  cmd->add_flag("--json", *json, "print one JSON object on stdout");
  cmd->add_option("--set", a->sets, "KEY=VALUE override of the recipe or the bond, applied to every test (repeatable)");
  CLI::Option* given =
      cmd->add_option("--packings", *packings, "judge the recipe over this many deposition seeds (mean +- se)")
          ->check(CLI::Range(1, lab::kTable1MaxPackings));
  cmd->add_option("--first-seed", a->first_seed, "first deposition seed of the packings (default 1)")
      ->check(CLI::Range(1, lab::kTable1MaxFirstSeed));
  cmd->add_option("--fit", a->fit, "fit E_b and alpha to test 1 (then 2-6 are predictions) or to all six")
      ->check(CLI::IsMember({"test1", "all"}));
  cmd->add_option("--max-evaluations", a->max_evaluations, "budget of the fit (default 40)")
      ->check(CLI::Range(lab::kTable1MinEvaluations, lab::kTable1MaxEvaluations));
  cmd->add_option("--scan", a->scan, "scan the recipes of a scan file (lab/table1_scan.h); results into --out");
  cmd->callback([a, json, packings, given] {
    if (*given) a->packings = *packings;
    const nlohmann::json t = lab::run_table1_request(*a, true);
    result::check_finite(t, "table1");
    if (t.contains("fit")) print_fit(t["fit"], a->fit == "all");
    else if (t.contains("packings") && t.contains("cases")) print_ensemble(t["cases"]);
    if (*json) std::cout << t.dump(2) << "\n";
    else if (t.contains("cases") && !t.contains("packings")) print_table(t);
    std::cerr << "table1: " << t["wall_s"].get<double>() << " s\n";
  });
}

}  // namespace granlab::app
