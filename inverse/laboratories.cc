#include "inverse/laboratories.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "calibrate/griffith.h"
#include "core/format.h"
#include "dem/labs/griffith.h"
#include "ensemble/ensemble.h"
#include "dem/scene/scene.h"
#include "dem/labs/wave_lab.h"
#include "inverse/wall_clock.h"

namespace granlab::inverse {

const std::array<const char*, kNumOutputs>& output_names() {
  static const std::array<const char*, kNumOutputs> names = {
      "c_l_paper_m_s", "c_s_paper_m_s", "nu_paper", "E_paper_Pa",
      "c_l_physical_m_s", "c_s_physical_m_s", "nu_physical", "E_physical_Pa",
      "n_bonds", "porosity", "rho_bulk_kg_m3",
      "K_Ic_Pa_sqrt_m", "K_Ic_per_bond_K_Ic", "bond_K_Ic_Pa_sqrt_m", "a0_m", "porosity_bulk"};
  return names;
}

namespace {

Outputs outputs_of(const dem::WaveLabResult& r) {
  Outputs y{};
  y[kClPaper] = r.paper.c_l_m_s;
  y[kCsPaper] = r.paper.c_s_m_s;
  y[kNuPaper] = r.paper.nu;
  y[kEPaper] = r.paper.E_over_rho_m2_s2 * r.rho_bulk_kg_m3;
  y[kClPhysical] = r.physical.c_l_m_s;
  y[kCsPhysical] = r.physical.c_s_m_s;
  y[kNuPhysical] = r.physical.nu;
  y[kEPhysical] = r.E_Pa;
  y[kNBonds] = double(r.n_bonds);
  y[kPorosity] = r.porosity;
  y[kRhoBulk] = r.rho_bulk_kg_m3;
  y[kPorosityBulk] = r.porosity_bulk;
  y[kKIc] = y[kKIcPerBondKIc] = y[kBondKIc] = y[kA0] = std::nan("");
  return y;
}

// The mean in seed order of the wave laboratory on each seed, the seeds spread over the ranks.
Outputs wave_mean(const std::string& scene, const std::vector<std::string>& sets, const std::vector<int>& seeds,
                  bool set_seed, const ensemble::Options& threads = {}) {
  const auto runs = ensemble::run_all(
      seeds.size(),
      [&](std::size_t i) {
        std::vector<std::string> s = sets;
        if (set_seed) s.push_back("sample.deposit.seed=" + std::to_string(seeds[i]));
        const Outputs y = outputs_of(dem::run_wave_lab(dem::load_scene(scene, s)));
        return std::vector<double>(y.begin(), y.end());
      },
      threads);
  Outputs mean{};
  for (const auto& r : runs) {
    ensemble::rethrow(r);
    for (int j = 0; j < kNumOutputs; ++j) mean[j] += r.values[j] / double(seeds.size());
  }
  return mean;
}

// What k = K_Ic / K_Ic_b depends on (not E_b, not K_Ic_b, not the deposition): see laboratories.h.
GriffithCache::Key griffith_key(const dem::Scene& sc, const GriffithLabSettings& g) {
  return {sc.bond.nu, sc.bond.alpha, sc.bond.beta, sc.radius_m, g.gap_m, double(g.rows * 100000 + g.columns)};
}

}  // namespace

Outputs evaluate_wave_lab(const std::string& scene, const std::vector<std::string>& sets, int packings,
                          const ensemble::Options& threads) {
  std::vector<int> seeds;
  for (int seed = 1; seed <= packings; ++seed) seeds.push_back(seed);
  return wave_mean(scene, sets, seeds, packings > 1, threads);
}

GriffithLabResult run_griffith_lab(const std::string& scene, const std::vector<std::string>& sets,
                                   const GriffithLabSettings& g) {
  const auto t0 = std::chrono::steady_clock::now();
  const dem::Scene sc = dem::load_scene(scene, sets);
  dem::GriffithSpec spec;
  spec.name = "study";
  spec.rows = g.rows;
  spec.columns = g.columns;
  spec.radius_m = sc.radius_m;
  spec.gap_m = g.gap_m;
  spec.density_kg_m3 = sc.density_kg_m3;
  spec.material = sc.bond;
  GriffithLabResult out;
  out.width_m = dem::width_m(spec);
  out.bond_K_Ic_Pa_sqrt_m = sc.bond.K_Ic_Pa_sqrt_m;
  std::vector<calibrate::CrackStrength> rows;
  for (int n : g.cracks) {
    const dem::StrengthResult r = dem::static_strength(spec, dem::CrackSet::Flat, n, dem::CrackLaw{});
    const double a = dem::half_length_m(spec, n);
    out.half_length_m.push_back(a);
    out.strength_Pa.push_back(r.strength_Pa);
    if (r.strength_Pa > 0) rows.push_back({a, r.strength_Pa, out.width_m});
  }
  if (rows.size() < 3) {
    out.K_Ic_Pa_sqrt_m = out.a0_m = std::nan("");
    out.diagnostics.push_back("griffith: fewer than 3 cracks broke a bond; no K_Ic");
  } else {
    const calibrate::GriffithFit f = calibrate::fit_griffith(rows);
    out.K_Ic_Pa_sqrt_m = f.griffith.K_Ic_Pa_sqrt_m ? f.griffith.K_Ic_Pa_sqrt_m->value : std::nan("");
    out.a0_m = f.griffith.a0_m ? f.griffith.a0_m->value : std::nan("");
    out.diagnostics = f.diagnostics;
    for (const auto& d : f.griffith.summary.diagnostics) out.diagnostics.push_back(d);
  }
  out.wall_s = seconds_since(t0);
  return out;
}

GriffithLabResult GriffithCache::get(const Key& key, const std::function<GriffithLabResult()>& compute) {
  std::promise<GriffithLabResult> mine;
  std::shared_future<GriffithLabResult> result;
  bool first = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto [it, inserted] = results_.try_emplace(key);
    if (inserted) it->second = mine.get_future().share();
    first = inserted;
    result = it->second;
  }
  if (first) {
    try {
      mine.set_value(compute());
    } catch (...) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        results_.erase(key);
      }
      mine.set_exception(std::current_exception());
      throw;
    }
  }
  return result.get();
}

Outputs evaluate_study(const Study& s, const std::vector<double>& x, const std::vector<int>& seeds,
                       bool derive_bond_toughness, GriffithLabResult* griffith_out, GriffithCache* cache) {
  const std::vector<std::string> sets = overrides_for(s, x);
  Outputs y = wave_mean(s.scene, sets, seeds, seeds.size() > 1 || (!seeds.empty() && seeds[0] != 1));
  const Target* k_target = find_target(s, Quantity::kKIc);
  if (!k_target) return y;  // no K_Ic target: the Griffith laboratory does not run
  GriffithLabResult g;
  if (derive_bond_toughness && cache) {
    // One sweep per (nu_b, alpha, beta, radius, gap) at the scene's K_Ic_b gives k.
    g = cache->get(griffith_key(dem::load_scene(s.scene, sets), s.griffith),
                   [&] { return run_griffith_lab(s.scene, sets, s.griffith); });
  } else {
    g = run_griffith_lab(s.scene, sets, s.griffith);
  }
  const double k = g.K_Ic_Pa_sqrt_m / g.bond_K_Ic_Pa_sqrt_m;
  y[kKIcPerBondKIc] = k;
  y[kA0] = g.a0_m;
  if (derive_bond_toughness) {
    y[kBondKIc] = k_target->value / k;
    y[kKIc] = k * y[kBondKIc];  // the target, by the exact proportionality
  } else {
    y[kBondKIc] = g.bond_K_Ic_Pa_sqrt_m;
    y[kKIc] = g.K_Ic_Pa_sqrt_m;
  }
  if (griffith_out) *griffith_out = g;
  return y;
}

std::vector<std::string> overrides_for(const Study& s, const std::vector<double>& x) {
  std::vector<std::string> sets = s.fixed;
  for (std::size_t i = 0; i < s.parameters.size(); ++i) sets.push_back(s.parameters[i].key + "=" + exact_number(x[i]));
  return sets;
}

PackingModel wave_lab_model(const Study& s) {
  // evaluate_study on {1} keeps the scene's own seed (which a packings = 1 study may fix), and
  // sets every other seed; averaged by the objective in seed order, the mean is bit for bit the
  // one evaluate_study gives on the whole block.
  auto cache = std::make_shared<GriffithCache>();
  return [s, cache](const std::vector<double>& x, int seed) {
    return evaluate_study(s, x, {seed}, true, nullptr, cache.get());
  };
}

}  // namespace granlab::inverse
