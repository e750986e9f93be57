// granlab inverse STUDY [--json] [--log FILE.h5] [--fresh] [--predict-table1] [--verify]
// An NLopt inverse study (inverse/run.h): free scene parameters, targets on the laboratories'
// outputs, every evaluation logged to HDF5 so an interrupted study resumes; then, when asked,
// the verification on fresh seeds and the Table 1 predictions (inverse/stages.h).
// Steps: parse, run the study, print the report (stderr) and the JSON (stdout, --json).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "core/output.h"
#include "core/result_check.h"
#include "ensemble/ensemble.h"
#include "inverse/run.h"
#include "inverse/stages.h"

namespace granlab::app {

namespace {

void print_targets(const nlohmann::json& targets) {
  for (const auto& t : targets) {
    const std::string name = t["quantity"].get<std::string>() + (t.contains("convention") ? " (" + t["convention"].get<std::string>() + ")" : "");
    std::fprintf(stderr, "  %-20s target %-10.5g achieved %-10.5g", name.c_str(), t["target"].get<double>(),
                 t["achieved"].is_number() ? t["achieved"].get<double>() : std::nan(""));
    if (t.contains("spread_sd"))
      std::fprintf(stderr, " (sd %.3g, se %.3g)", t["spread_sd"].get<double>(), t["standard_error"].get<double>());
    else if (t.contains("standard_error") && t["standard_error"].is_number())
      std::fprintf(stderr, " (se %.3g)", t["standard_error"].get<double>());
    std::fprintf(stderr, " error %+7.2f %%",
                 t["relative_error"].is_number() ? 100 * t["relative_error"].get<double>() : std::nan(""));
    if (t.contains("tolerance"))
      std::fprintf(stderr, "  (tolerance %.2g %%: %s)", 100 * t["tolerance"].get<double>(),
                   t["reached"].get<bool>() ? "reached" : "NOT reached");
    std::fprintf(stderr, "\n");
  }
}

void print_answer(const nlohmann::json& j) {
  std::fprintf(stderr, "\n%s (%s, %d packing(s))\n", j["title"].get<std::string>().c_str(),
               j["algorithm"].get<std::string>().c_str(), j["packings"].get<int>());
  std::fprintf(stderr, "best parameters (objective %.3e):\n", j["objective"].get<double>());
  for (const auto& [k, v] : j["parameters"].items()) std::fprintf(stderr, "  %-28s %.6g\n", k.c_str(), v.get<double>());
  if (j.contains("derived"))
    for (const auto& [k, v] : j["derived"].items())
      std::fprintf(stderr, "  %-28s %.6g (derived)\n", k.c_str(), v.is_number() ? v.get<double>() : std::nan(""));
  const auto& ts = j["training_seeds"];
  std::fprintf(stderr, "targets on the training seeds %d-%d (mean over packings, standard error of the mean):\n",
               ts["first"].get<int>(), ts["last"].get<int>());
  print_targets(j["targets"]);
}

void print_validation(const nlohmann::json& v) {
  std::fprintf(stderr, "validation: the %d best distinct candidates on seeds %d-%d:\n",
               v["candidates_asked"].get<int>(), v["seeds"]["first"].get<int>(), v["seeds"]["last"].get<int>());
  for (const auto& c : v["candidates"]) {
    std::fprintf(stderr, "  %s #%d", c["chosen"].get<bool>() ? "*" : " ", c["rank_on_training"].get<int>());
    for (const auto& [k, x] : c["parameters"].items()) std::fprintf(stderr, " %s=%.5g", k.c_str(), x.get<double>());
    std::fprintf(stderr, "  f training %.3e validation %.3e\n", c["training_objective"].get<double>(),
                 c["validation_objective"].get<double>());
  }
  std::fprintf(stderr, "targets on the validation seeds (the chosen candidate; %s):\n",
               v["reached"].get<bool>() ? "every target reached" : "NOT every target reached");
  print_targets(v["targets"]);
}

void print_counts(const nlohmann::json& j) {
  if (j.contains("range_over_evaluations")) {
    std::fprintf(stderr, "range over the evaluations run:");
    for (const auto& [k, v] : j["range_over_evaluations"].items())
      std::fprintf(stderr, "  %s [%.4g, %.4g]", k.c_str(), v[0].get<double>(), v[1].get<double>());
    std::fprintf(stderr, "\n");
  }
  std::fprintf(stderr, "%s; %d evaluations: %d run, %d from the cache (%d read back from %s)",
               j["stop_reason"].get<std::string>().c_str(), j["evaluations"].get<int>(), j["runs"].get<int>(),
               j["from_cache"].get<int>(), j["resumed_from_log"].get<int>(), j["log"].get<std::string>().c_str());
  if (j.contains("validation"))
    std::fprintf(stderr, "; %d validations: %d run, %d from the cache", j["validation"]["evaluations"].get<int>(),
                 j["validation"]["runs"].get<int>(), j["validation"]["from_cache"].get<int>());
  std::fprintf(stderr, "; %.1f s\n", j["wall_s"].get<double>());
}

void print_verification(const nlohmann::json& v) {
  std::fprintf(stderr, "\nverification on fresh seeds");
  for (const auto& e : v["seeds"]) std::fprintf(stderr, " %d", e["seed"].get<int>());
  std::fprintf(stderr, " (wave laboratory: mean, sd over seeds, standard error of the mean");
  if (v.contains("griffith"))
    std::fprintf(stderr, "; Griffith laboratory %d x %d, K_Ic_b %.6g, a0 %.3g m, refitted",
                 v["griffith"]["rows"].get<int>(), v["griffith"]["columns"].get<int>(),
                 v["griffith"]["bond_K_Ic_Pa_sqrt_m"].get<double>(), v["griffith"]["a0_m"].get<double>());
  std::fprintf(stderr, "):\n");
  print_targets(v["targets"]);
}

void print_table1(const nlohmann::json& t1) {
  std::fprintf(stderr, "\nTable 1 from the fitted parameters (paper convention), model | paper:\n");
  std::fprintf(stderr, "%-4s %-40s %7s %7s %6s %9s %6s | %7s %7s %6s %9s %6s\n", "test", "", "c_l", "c_s", "nu",
               "E/rho", "bonds", "c_l", "c_s", "nu", "E/rho", "bonds");
  for (const auto& c : t1["cases"]) {
    const auto& p = c["paper"];
    std::fprintf(stderr, "%-4d %-40s %7.0f %7.0f %6.3f %9.3g %6.0f | %7.0f %7.0f %6.3f %9.3g %6d\n", c["test"].get<int>(),
                 c["description"].get<std::string>().c_str(), c["c_l_m_s"].get<double>(), c["c_s_m_s"].get<double>(),
                 c["nu"].get<double>(), c["E_over_rho_m2_s2"].get<double>(), c["n_bonds"].get<double>(),
                 p["c_l_m_s"].get<double>(), p["c_s_m_s"].get<double>(), p["nu"].get<double>(),
                 p["E_over_rho_m2_s2"].get<double>(), p["n_bonds"].get<int>());
  }
  if (t1.contains("bond_modulus")) {
    const auto& b = t1["bond_modulus"];
    std::fprintf(stderr, "fitted bond modulus %.4g GPa: %.1f %% of the paper's %.4g GPa (%+.1f %%)\n",
                 b["fitted_Pa"].get<double>() / 1e9, 100 * b["fitted_over_paper"].get<double>(),
                 b["paper_Pa"].get<double>() / 1e9, 100 * b["relative_difference"].get<double>());
  }
}

void print_result(const nlohmann::json& j) {
  print_answer(j);
  if (j.contains("validation")) print_validation(j["validation"]);
  print_counts(j);
  if (j.contains("verification")) print_verification(j["verification"]);
  if (j.contains("table1")) print_table1(j["table1"]);
}

}  // namespace

void register_inverse(CLI::App& app) {
  auto o = std::make_shared<inverse::RunOptions>();
  auto json = std::make_shared<bool>(false);
  const std::string seeds = std::to_string(inverse::kDefaultVerifySeeds.front()) + "-" +
                            std::to_string(inverse::kDefaultVerifySeeds.back());
  auto* cmd = app.add_subcommand("inverse", "An NLopt inverse study: micro parameters for target macroscopic behaviour");
  cmd->add_option("STUDY", o->study, "study file (TOML, e.g. data/studies/paper_table1.toml)")->required();
  cmd->add_option("--log", o->log, "HDF5 log of every evaluation; resumed when it exists (default: ./STEM.inverse.h5)");
  cmd->add_flag("--fresh", o->fresh, "ignore and overwrite an existing log");
  cmd->add_flag("--predict-table1", o->predict_table1, "then run Table 1 tests 1-6 from the fitted parameters");
  cmd->add_flag("--verify", o->verify,
                "then rerun the laboratories with the best parameters on fresh seeds (the study's verify_seeds, "
                "default " + seeds + ")");
  cmd->add_flag("--json", *json, "print one JSON object on stdout");
  cmd->callback([o, json] {
    output::check_file("--log", o->log.empty() ? inverse::default_log_path(o->study) : o->log, {o->study});
    const nlohmann::json j = inverse::run_inverse(*o);
    result::check_finite(j, "inverse");
    if (!ensemble::is_root()) return;  // every rank has the same answer; rank 0 reports it
    if (*json) std::cout << j.dump(2) << "\n";
    print_result(j);
  });
}

}  // namespace granlab::app
