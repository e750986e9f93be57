#include "inverse/stages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "core/errors.h"
#include "ensemble/ensemble.h"
#include "inverse/laboratories.h"
#include "inverse/packings.h"
#include "inverse/report.h"
#include "lab/table1.h"

namespace granlab::inverse {

namespace {

// The Griffith laboratory's rerun for the verification, into the mean outputs (its numbers do
// not scatter over the wave laboratory's seeds: standard deviation 0).
nlohmann::json verify_griffith(const Study& s, const Study& wave_only, const Evaluation& best, Outputs& mean,
                               Outputs& sd) {
  std::cerr << "inverse: verifying K_Ic (Griffith laboratory, " << s.griffith.rows << " x " << s.griffith.columns
            << ")\n";
  const GriffithLabResult g = run_griffith_lab(s.scene, overrides_for(wave_only, best.x), s.griffith);
  mean[kKIc] = g.K_Ic_Pa_sqrt_m;
  mean[kBondKIc] = g.bond_K_Ic_Pa_sqrt_m;
  mean[kKIcPerBondKIc] = g.K_Ic_Pa_sqrt_m / g.bond_K_Ic_Pa_sqrt_m;
  mean[kA0] = g.a0_m;
  sd[kKIc] = sd[kBondKIc] = sd[kKIcPerBondKIc] = sd[kA0] = 0;
  return {{"rows", s.griffith.rows},           {"columns", s.griffith.columns},
          {"gap_m", s.griffith.gap_m},         {"width_m", g.width_m},
          {"cracks_n_bonds", s.griffith.cracks}, {"half_length_m", g.half_length_m},
          {"strength_Pa", g.strength_Pa},      {"K_Ic_Pa_sqrt_m", g.K_Ic_Pa_sqrt_m},
          {"a0_m", g.a0_m},                    {"bond_K_Ic_Pa_sqrt_m", g.bond_K_Ic_Pa_sqrt_m},
          {"diagnostics", g.diagnostics},      {"wall_s", g.wall_s}};
}

// Each target at the mean over the seeds, with the spread (sd over the seeds; `var` holds the
// variances) and the standard error of that mean over n seeds.
nlohmann::json verified_targets(const Study& s, const Outputs& mean, const Outputs& var, std::size_t n) {
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : s.targets) {
    nlohmann::json j = target_json(t, mean);
    j["spread_sd"] = output_for(t, var) >= 0 ? std::sqrt(output_for(t, var)) : 0.0;
    j["standard_error"] = output_for(t, var) >= 0 ? std::sqrt(output_for(t, var) / double(n)) : 0.0;
    targets.push_back(j);
  }
  return targets;
}

}  // namespace

nlohmann::json verify(const Study& s, const Evaluation& best, std::vector<int> seeds,
                      const ensemble::Options& threads) {
  if (seeds.empty()) seeds.assign(kDefaultVerifySeeds.begin(), kDefaultVerifySeeds.end());
  Study wave_only = s;
  wave_only.targets.clear();
  if (find_target(s, Quantity::kKIc)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "bond.K_Ic_Pa_sqrt_m=%.17g", best.y[kBondKIc]);
    wave_only.fixed.push_back(buf);
  }
  // The seeds spread over the ranks (inverse/packings.h); a seed that fails is reported with
  // its reason and left out of the mean, which is over the seeds that ran.
  if (ensemble::is_root()) std::cerr << "inverse: verifying on " << seeds.size() << " seeds\n";
  const PerSeed runs = run_seeds(
      [&wave_only](const std::vector<double>& x, int seed) { return evaluate_study(wave_only, x, {seed}, false); },
      best.x, seeds, threads);
  std::vector<Outputs> per_seed;
  nlohmann::json seeds_out = nlohmann::json::array(), failed = nlohmann::json::array();
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if (!runs.failure[i].empty()) {
      failed.push_back({{"seed", seeds[i]}, {"reason", runs.failure[i]}});
      continue;
    }
    per_seed.push_back(runs.y[i]);
    seeds_out.push_back({{"seed", seeds[i]}, {"outputs", outputs_json(per_seed.back())}});
  }
  if (per_seed.empty()) throw ResultError("inverse: the verification failed on every seed: " + runs.failure[0]);
  // The mean, and the sample variance (with n - 1, and n = 1 read as 1) over the seeds.
  Outputs mean{}, var{};
  for (const auto& y : per_seed)
    for (int i = 0; i < kNumOutputs; ++i) mean[i] += y[i] / double(per_seed.size());
  for (const auto& y : per_seed)
    for (int i = 0; i < kNumOutputs; ++i)
      var[i] += (y[i] - mean[i]) * (y[i] - mean[i]) / std::max<double>(1, double(per_seed.size()) - 1);
  nlohmann::json out = {{"seeds", seeds_out}, {"failed_seeds", failed}};
  if (find_target(s, Quantity::kKIc)) out["griffith"] = verify_griffith(s, wave_only, best, mean, var);
  out["targets"] = verified_targets(s, mean, var, per_seed.size());
  out["mean_outputs"] = outputs_json(mean);
  return out;
}

namespace {

// One Table 1 case's outputs beside the paper's.
nlohmann::json table1_case(const nlohmann::json& pc, const std::vector<std::string>& changes, const Outputs& y) {
  return {{"test", pc["test"]},
          {"description", pc["description"]},
          {"changes", changes},
          {"c_l_m_s", y[kClPaper]},
          {"c_s_m_s", y[kCsPaper]},
          {"nu", y[kNuPaper]},
          {"E_over_rho_m2_s2", y[kEPaper] / y[kRhoBulk]},
          {"n_bonds", y[kNBonds]},
          {"porosity", y[kPorosity]},
          {"physical", {{"c_l_m_s", y[kClPhysical]}, {"c_s_m_s", y[kCsPhysical]},
                        {"nu", y[kNuPhysical]}, {"E_Pa", y[kEPhysical]}}},
          {"paper", {{"c_l_m_s", pc["c_l_m_s"]}, {"c_s_m_s", pc["c_s_m_s"]}, {"nu", pc["nu"]},
                     {"E_over_rho_m2_s2", pc["E_over_rho_m2_s2"]}, {"n_bonds", pc["n_bonds"]}}}};
}

}  // namespace

nlohmann::json predict_table1(const Study& s, const Evaluation& best, const ensemble::Options& threads) {
  const std::map<std::string, double> paper_test1 = {{"bond.E_Pa", kPaperBondModulusPa},
                                                     {"bond.bonding_gap_m", 0.25e-3}};
  std::map<std::string, double> fitted;
  for (std::size_t i = 0; i < s.parameters.size(); ++i) fitted[s.parameters[i].key] = best.x[i];
  const double E_fit = fitted.count("bond.E_Pa") ? fitted["bond.E_Pa"] : -1;
  const double scale = E_fit > 0 ? E_fit / kPaperBondModulusPa : 1.0;
  const nlohmann::json paper = lab::load_paper_table1();
  nlohmann::json cases = nlohmann::json::array();
  std::map<std::string, std::pair<double, double>> rescale;
  for (const auto& [key, test1] : paper_test1)
    if (fitted.count(key)) rescale[key] = {test1, fitted[key]};
  for (const auto& pc : paper["cases"]) {
    const std::vector<std::string> changes = lab::scaled_changes(pc, rescale);
    Outputs y = best.y;
    if (!changes.empty()) {
      if (ensemble::is_root()) std::cerr << "inverse: predicting Table 1 test " << pc["test"].get<int>() << " ("
                << pc["description"].get<std::string>() << ")\n";
      std::vector<std::string> sets = overrides_for(s, best.x);
      sets.insert(sets.end(), changes.begin(), changes.end());
      y = evaluate_wave_lab(s.scene, sets, s.packings, threads);
    }
    cases.push_back(table1_case(pc, changes, y));
  }
  nlohmann::json out = {{"convention", "paper (c = 2 L cycles / time)"}, {"cases", cases}};
  if (E_fit > 0)
    out["bond_modulus"] = {{"fitted_Pa", E_fit},
                           {"paper_Pa", kPaperBondModulusPa},
                           {"fitted_over_paper", scale},
                           {"relative_difference", scale - 1}};
  return out;
}

}  // namespace granlab::inverse
