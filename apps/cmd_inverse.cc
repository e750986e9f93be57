// granlab inverse STUDY [--json] [--log FILE.h5] [--fresh] [--predict-table1] [--verify]
// An NLopt inverse study (calibrate/inverse.h): free scene parameters, targets on the wave
// laboratory's outputs, every evaluation logged to HDF5 so an interrupted study resumes.
// With --predict-table1 (or predict_table1 = true in the study) the best parameters then
// run the paper's Table 1 tests 2-6 as predictions, each changing only what the paper
// changes relative to test 1 (a bond modulus is scaled by the fitted E_b / 20 GPa).
// With --verify (or verify_seeds in the study) the best parameters, with the derived bond
// toughness of a K_Ic target, rerun the laboratories on fresh seeds (default 11-13): the wave
// laboratory per seed, and the Griffith laboratory with that toughness and a fresh K_Ic fit,
// reported beside the targets.
// With validate_candidates in the study, the answer is the candidate chosen on the validation
// seeds (calibrate/inverse.h); both its training and its validation numbers are reported, each
// target with the standard error of its mean over the packings, and "reached" means reached
// on the validation seeds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>

#include "apps/commands.h"
#include "lab/table1.h"
#include "inverse/inverse.h"
#include "inverse/study.h"
#include "core/errors.h"

namespace granlab::app {

namespace {

namespace cal = granlab::inverse;

constexpr double kPaperBondModulusPa = 20e9;  // physics.md 6.1: 2920 MPa is 14.6 % of E_b

struct InverseArgs {
  std::string study;
  std::string log;
  bool json = false, fresh = false, predict_table1 = false, verify = false;
};

// Steps: load, resume, optimise, predict, report.
nlohmann::json outputs_json(const cal::Outputs& y) {
  nlohmann::json j;
  for (int i = 0; i < cal::kNumOutputs; ++i) j[cal::output_names()[i]] = y[i];
  j["E_over_rho_paper_m2_s2"] = y[cal::kEPaper] / y[cal::kRhoBulk];
  j["E_over_rho_physical_m2_s2"] = y[cal::kEPhysical] / y[cal::kRhoBulk];
  return j;
}

// A number, or null when it is not finite (JSON has no NaN).
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// Each target at one evaluation: the mean over its packings, the standard error of that mean
// over the packings (null when unknown), the relative error and, with a tolerance, whether it
// is met.
nlohmann::json targets_json(const cal::Study& s, const cal::Evaluation& e) {
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : s.targets) {
    nlohmann::json j = {{"quantity", cal::quantity_name(t.quantity)},
                        {"target", t.value},
                        {"achieved", cal::output_for(t, e.y)},
                        {"standard_error", number_or_null(cal::standard_error_for(t, e.se))},
                        {"relative_error", cal::relative_error(t, e.y)},
                        {"weight", t.weight}};
    if (cal::has_convention(t.quantity)) j["convention"] = t.paper_convention ? "paper" : "physical";
    if (t.tolerance >= 0) {
      j["tolerance"] = t.tolerance;
      j["reached"] = std::abs(cal::relative_error(t, e.y)) <= t.tolerance;
    }
    targets.push_back(j);
  }
  return targets;
}

nlohmann::json seeds_json(const cal::SeedBlock& b) {
  return {{"first", b.first}, {"last", b.first + b.count - 1}, {"packings", b.count}};
}

nlohmann::json params_json(const cal::Study& s, const std::vector<double>& x) {
  nlohmann::json params = nlohmann::json::object();
  for (std::size_t i = 0; i < s.parameters.size(); ++i) params[s.parameters[i].key] = x[i];
  return params;
}

nlohmann::json result_json(const cal::Study& s, const cal::StudyResult& r, const std::string& log) {
  nlohmann::json j = {{"study", s.path},      {"title", s.title},
                      {"scene", s.scene},     {"algorithm", cal::algorithm_name(s.algorithm)},
                      {"packings", s.packings}, {"fixed", s.fixed},
                      {"training_seeds", seeds_json(cal::training_seeds(s))},
                      {"parameters", params_json(s, r.best.x)}, {"objective", r.best.objective},
                      {"targets", targets_json(s, r.best)},   {"outputs", outputs_json(r.best.y)},
                      {"reached", r.reached}, {"reached_on_training", r.reached_on_training},
                      {"reached_on", r.validated ? "validation seeds" : "training seeds"},
                      {"stop_reason", r.stop_reason},
                      {"evaluations", r.calls}, {"runs", r.runs},
                      {"from_cache", r.cache_hits}, {"resumed_from_log", r.resumed},
                      {"log", log},           {"wall_s", r.wall_s}};
  if (r.validated) {
    nlohmann::json candidates = nlohmann::json::array();
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const auto& c = r.candidates[i];
      candidates.push_back({{"rank_on_training", i + 1},
                            {"parameters", params_json(s, c.training.x)},
                            {"training_objective", c.training.objective},
                            {"validation_objective", c.validation.objective},
                            {"chosen", c.training.x == r.best.x},
                            {"training_targets", targets_json(s, c.training)},
                            {"validation_targets", targets_json(s, c.validation)}});
    }
    j["validation"] = {{"seeds", seeds_json(r.validation.seeds)},
                       {"candidates_asked", s.validate_candidates},
                       {"objective", r.validation.objective},
                       {"targets", targets_json(s, r.validation)},
                       {"outputs", outputs_json(r.validation.y)},
                       {"reached", r.reached},
                       {"candidates", candidates},
                       {"evaluations", r.validation_calls},
                       {"runs", r.validation_runs},
                       {"from_cache", r.validation_cache_hits}};
  }
  return j;
}

// Table 1 tests 1-6 from the fitted parameters. Test 1 is the fit itself. A case that sets
// a key the study fitted (E_b; the bonding gap when free) keeps the paper's ratio to its
// test-1 value: "1/2 E_b" is half the fitted E_b, not 10 GPa.
nlohmann::json predict_table1(const cal::Study& s, const cal::Evaluation& best) {
  const std::map<std::string, double> paper_test1 = {{"bond.E_Pa", kPaperBondModulusPa},
                                                     {"bond.bonding_gap_m", 0.25e-3}};
  std::map<std::string, double> fitted;
  for (std::size_t i = 0; i < s.parameters.size(); ++i) fitted[s.parameters[i].key] = best.x[i];
  const double E_fit = fitted.count("bond.E_Pa") ? fitted["bond.E_Pa"] : -1;
  const double scale = E_fit > 0 ? E_fit / kPaperBondModulusPa : 1.0;
  const nlohmann::json paper = lab::load_paper_table1();
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& pc : paper["cases"]) {
    std::vector<std::string> changes;
    for (const auto& set : pc["set"]) {
      std::string e = set.get<std::string>();
      const std::string key = e.substr(0, e.find('='));
      if (fitted.count(key) && paper_test1.count(key)) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s=%.17g", key.c_str(),
                      std::stod(e.substr(key.size() + 1)) / paper_test1.at(key) * fitted[key]);
        e = buf;
      }
      changes.push_back(e);
    }
    cal::Outputs y = best.y;
    if (!changes.empty()) {
      std::cerr << "inverse: predicting Table 1 test " << pc["test"].get<int>() << " ("
                << pc["description"].get<std::string>() << ")\n";
      std::vector<std::string> sets = cal::overrides_for(s, best.x);
      sets.insert(sets.end(), changes.begin(), changes.end());
      y = cal::evaluate_wave_lab(s.scene, sets, s.packings);
    }
    cases.push_back({{"test", pc["test"]},
                     {"description", pc["description"]},
                     {"changes", changes},
                     {"c_l_m_s", y[cal::kClPaper]},
                     {"c_s_m_s", y[cal::kCsPaper]},
                     {"nu", y[cal::kNuPaper]},
                     {"E_over_rho_m2_s2", y[cal::kEPaper] / y[cal::kRhoBulk]},
                     {"n_bonds", y[cal::kNBonds]},
                     {"porosity", y[cal::kPorosity]},
                     {"physical", {{"c_l_m_s", y[cal::kClPhysical]}, {"c_s_m_s", y[cal::kCsPhysical]},
                                   {"nu", y[cal::kNuPhysical]}, {"E_Pa", y[cal::kEPhysical]}}},
                     {"paper", {{"c_l_m_s", pc["c_l_m_s"]}, {"c_s_m_s", pc["c_s_m_s"]}, {"nu", pc["nu"]},
                                {"E_over_rho_m2_s2", pc["E_over_rho_m2_s2"]}, {"n_bonds", pc["n_bonds"]}}}});
  }
  nlohmann::json out = {{"convention", "paper (c = 2 L cycles / time)"}, {"cases", cases}};
  if (E_fit > 0)
    out["bond_modulus"] = {{"fitted_Pa", E_fit},
                           {"paper_Pa", kPaperBondModulusPa},
                           {"fitted_over_paper", scale},
                           {"relative_difference", scale - 1}};
  return out;
}

// The best parameters on fresh seeds. A K_Ic target's derived bond toughness becomes a fixed
// override, and the Griffith laboratory runs with it (nothing derived: a real rerun and fit).
nlohmann::json verify(const cal::Study& s, const cal::Evaluation& best, std::vector<int> seeds) {
  if (seeds.empty()) seeds = {11, 12, 13};
  cal::Study wave_only = s;
  wave_only.targets.clear();
  if (cal::find_target(s, cal::Quantity::kKIc)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "bond.K_Ic_Pa_sqrt_m=%.17g", best.y[cal::kBondKIc]);
    wave_only.fixed.push_back(buf);
  }
  std::vector<cal::Outputs> per_seed;
  nlohmann::json seeds_json = nlohmann::json::array();
  for (int seed : seeds) {
    std::cerr << "inverse: verifying on seed " << seed << "\n";
    per_seed.push_back(cal::evaluate_study(wave_only, best.x, {seed}, false));
    seeds_json.push_back({{"seed", seed}, {"outputs", outputs_json(per_seed.back())}});
  }
  cal::Outputs mean{}, sd{};
  for (const auto& y : per_seed)
    for (int i = 0; i < cal::kNumOutputs; ++i) mean[i] += y[i] / double(per_seed.size());
  for (const auto& y : per_seed)
    for (int i = 0; i < cal::kNumOutputs; ++i)
      sd[i] += (y[i] - mean[i]) * (y[i] - mean[i]) / std::max<double>(1, double(per_seed.size()) - 1);
  nlohmann::json out = {{"seeds", seeds_json}};
  if (cal::find_target(s, cal::Quantity::kKIc)) {
    std::cerr << "inverse: verifying K_Ic (Griffith laboratory, " << s.griffith.rows << " x " << s.griffith.columns
              << ")\n";
    const cal::GriffithLabResult g = cal::run_griffith_lab(s.scene, cal::overrides_for(wave_only, best.x), s.griffith);
    mean[cal::kKIc] = g.K_Ic_Pa_sqrt_m;
    mean[cal::kBondKIc] = g.bond_K_Ic_Pa_sqrt_m;
    mean[cal::kKIcPerBondKIc] = g.K_Ic_Pa_sqrt_m / g.bond_K_Ic_Pa_sqrt_m;
    mean[cal::kA0] = g.a0_m;
    sd[cal::kKIc] = sd[cal::kBondKIc] = sd[cal::kKIcPerBondKIc] = sd[cal::kA0] = 0;
    out["griffith"] = {{"rows", s.griffith.rows},           {"columns", s.griffith.columns},
                       {"gap_m", s.griffith.gap_m},         {"width_m", g.width_m},
                       {"cracks_n_bonds", s.griffith.cracks}, {"half_length_m", g.half_length_m},
                       {"strength_Pa", g.strength_Pa},      {"K_Ic_Pa_sqrt_m", g.K_Ic_Pa_sqrt_m},
                       {"a0_m", g.a0_m},                    {"bond_K_Ic_Pa_sqrt_m", g.bond_K_Ic_Pa_sqrt_m},
                       {"diagnostics", g.diagnostics},      {"wall_s", g.wall_s}};
  }
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : s.targets) {
    nlohmann::json j = {{"quantity", cal::quantity_name(t.quantity)},
                        {"target", t.value},
                        {"achieved", cal::output_for(t, mean)},
                        {"spread_sd", cal::output_for(t, sd) >= 0 ? std::sqrt(cal::output_for(t, sd)) : 0.0},
                        {"standard_error", cal::output_for(t, sd) >= 0
                                               ? std::sqrt(cal::output_for(t, sd) / double(per_seed.size()))
                                               : 0.0},
                        {"relative_error", cal::relative_error(t, mean)}};
    if (cal::has_convention(t.quantity)) j["convention"] = t.paper_convention ? "paper" : "physical";
    if (t.tolerance >= 0) {
      j["tolerance"] = t.tolerance;
      j["reached"] = std::abs(cal::relative_error(t, mean)) <= t.tolerance;
    }
    targets.push_back(j);
  }
  out["targets"] = targets;
  out["mean_outputs"] = outputs_json(mean);
  return out;
}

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

void print_result(const nlohmann::json& j) {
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
  if (j.contains("validation")) {
    const auto& v = j["validation"];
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
  if (j.contains("verification")) {
    const auto& v = j["verification"];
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
  if (!j.contains("table1")) return;
  const auto& t1 = j["table1"];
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
    std::fprintf(stderr, "fitted bond modulus %.4g GPa: %.1f %% of the paper's 20 GPa (%+.1f %%)\n",
                 b["fitted_Pa"].get<double>() / 1e9, 100 * b["fitted_over_paper"].get<double>(),
                 100 * b["relative_difference"].get<double>());
  }
}

}  // namespace

void register_inverse(CLI::App& app) {
  auto a = std::make_shared<InverseArgs>();
  auto* cmd = app.add_subcommand("inverse", "An NLopt inverse study: micro parameters for target macroscopic behaviour");
  cmd->add_option("STUDY", a->study, "study file (TOML, e.g. data/studies/paper_table1.toml)")->required();
  cmd->add_option("--log", a->log, "HDF5 log of every evaluation; resumed when it exists (default: ./STEM.inverse.h5)");
  cmd->add_flag("--fresh", a->fresh, "ignore and overwrite an existing log");
  cmd->add_flag("--predict-table1", a->predict_table1, "then run Table 1 tests 1-6 from the fitted parameters");
  cmd->add_flag("--verify", a->verify,
                "then rerun the laboratories with the best parameters on fresh seeds (the study's verify_seeds, "
                "default 11-13)");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->callback([a] {
    const cal::Study study = cal::load_study(a->study);
    const std::string log =
        a->log.empty() ? std::filesystem::path(a->study).stem().string() + ".inverse.h5" : a->log;
    cal::Objective objective(study, cal::wave_lab_model(study), log, a->fresh, true);
    const cal::StudyResult r = cal::run_study(objective, true);
    nlohmann::json j = result_json(study, r, log);
    if (cal::find_target(study, cal::Quantity::kKIc))
      j["derived"] = {{"bond.K_Ic_Pa_sqrt_m", r.best.y[cal::kBondKIc]},
                      {"K_Ic_per_bond_K_Ic", r.best.y[cal::kKIcPerBondKIc]},
                      {"a0_m", r.best.y[cal::kA0]}};
    nlohmann::json range = nlohmann::json::object();
    for (const auto& t : study.targets) {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const auto& e : objective.evaluations()) {
        const double v = cal::output_for(t, e.y);
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
      if (lo <= hi) range[cal::quantity_name(t.quantity)] = {lo, hi};
    }
    j["range_over_evaluations"] = range;
    if (a->verify || !study.verify_seeds.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      j["verification"] = verify(study, r.best, study.verify_seeds);
      j["verification"]["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (a->predict_table1 || study.predict_table1) {
      const auto t0 = std::chrono::steady_clock::now();
      j["table1"] = predict_table1(study, r.best);
      j["table1"]["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (a->json) std::cout << j.dump(2) << "\n";
    print_result(j);
  });
}

}  // namespace granlab::app
