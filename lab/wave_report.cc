#include "lab/wave_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "dem/scene/scene.h"
#include "plot/plot.h"

namespace granlab::lab {

namespace {

// A quantity that is not determined (or does not apply) is null, never a NaN (core/result_check.h).
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json speeds_json(const analysis::WaveSpeeds& s) {
  return {{"arrival_m_s", num(s.arrival_m_s)},
          {"arrival_r2", num(s.arrival_r2)},
          {"spectrum_m_s", num(s.spectrum_m_s)},
          {"period_s", num(s.period_s)},
          {"paper_cycles_m_s", num(s.paper_cycles_m_s)},
          {"cycles", num(s.cycles)},
          {"cycle_time_s", num(s.cycle_time_s)},
          {"notes", s.notes}};
}

nlohmann::json elastic_json(const dem::ElasticFromSpeeds& e) {
  // nu and E/rho are null when the speeds fit no isotropic solid (c_l / c_s <= 2 / sqrt(3)).
  return {{"c_l_m_s", num(e.c_l_m_s)}, {"c_s_m_s", num(e.c_s_m_s)}, {"nu", num(e.nu)},
          {"E_over_rho_m2_s2", num(e.E_over_rho_m2_s2)}};
}

}  // namespace

nlohmann::json wave_json(const dem::WaveLabResult& r) {
  nlohmann::json j;
  j["c_l_m_s"] = num(r.physical.c_l_m_s);
  j["c_s_m_s"] = num(r.physical.c_s_m_s);
  j["nu"] = num(r.physical.nu);
  j["E_over_rho_m2_s2"] = num(r.physical.E_over_rho_m2_s2);
  j["E_Pa"] = num(r.E_Pa);
  j["rho_bulk_kg_m3"] = r.rho_bulk_kg_m3;
  j["n_particles"] = r.n_particles;
  j["n_bonds"] = r.n_bonds;
  j["porosity"] = r.porosity;
  j["porosity_bulk"] = num(r.porosity_bulk);  // null for a lattice: no deposit, no bulk window
  j["porosity_profile"] = {{"slab_m", 4e-3}, {"from", "the floor"}, {"porosity", r.porosity_profile}};
  j["coordination"] = r.coordination;
  j["height_m"] = r.height_m;
  j["width_m"] = r.width_m;
  j["length_m"] = r.length_m;
  j["dt_s"] = r.dt_s;
  j["dt_stable_s"] = r.dt_stable_s;
  j["stable_step_method"] = r.stable_method;
  j["steps"] = r.steps;
  j["wall_s"] = r.wall_s;
  j["convention"] =
      "c_l_m_s, c_s_m_s, nu, E: physical (arrival-time regression across the six regions); "
      "estimators.paper_convention: the paper's cycle count, c = 2 L cycles / time";
  j["estimators"] = {{"p", speeds_json(r.p.speeds)},
                     {"s", speeds_json(r.s.speeds)},
                     {"spectrum_4L_over_T", elastic_json(r.spectral)},
                     {"paper_convention", elastic_json(r.paper)}};
  j["shadow_energy_drift"] = {{"p", r.p.shadow_drift}, {"s", r.s.shadow_drift}};
  return j;
}

void write_wave_figures(const dem::WaveLabResult& r, const std::string& dir, const std::string& prefix) {
  std::filesystem::create_directories(dir);
  const dem::World& w = r.world;
  std::vector<plot::Disk> disks;
  std::vector<plot::Segment> segs;
  for (std::size_t k = 0; k < w.p.size(); ++k)
    disks.push_back({w.p.x[k] * 1e3, w.p.y[k] * 1e3, w.p.r[k] * 1e3, w.p.inv_m[k] == 0 ? 3 : 0, w.p.inv_m[k] == 0});
  for (std::size_t k = 0; k < w.bonds.size(); ++k)
    if (!w.bonds.broken[k])
      segs.push_back({w.p.x[w.bonds.i[k]] * 1e3, w.p.y[w.bonds.i[k]] * 1e3, w.p.x[w.bonds.j[k]] * 1e3,
                      w.p.y[w.bonds.j[k]] * 1e3, 1, 1.5});
  std::vector<plot::Band> bands;
  for (std::size_t g = 0; g < r.regions.regions.size(); ++g) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int k : r.regions.regions[g]) {
      lo = std::min(lo, w.p.y[k] - w.p.r[k]);
      hi = std::max(hi, w.p.y[k] + w.p.r[k]);
    }
    if (std::isfinite(lo)) bands.push_back({lo * 1e3, hi * 1e3, int(g % 2 ? 4 : 2)});
  }
  plot::scene_plot(dir + "/" + prefix + "fig2_sample.png",
                   "Sample: " + std::to_string(r.n_particles) + " disks, " + std::to_string(r.n_bonds) +
                       " bonds (mm; driven disks filled, regions shaded)",
                   disks, segs, bands);
  auto histories = [&](const dem::WaveTest& t, const std::string& name, const std::string& comp) {
    std::vector<std::pair<plot::Axes, std::vector<plot::Series>>> panels;
    for (int g = int(t.record.velocity.size()) - 1; g >= 0; --g) {
      plot::Series s;
      for (std::size_t k = 0; k < t.record.velocity[g].size(); ++k) {
        s.x.push_back(double(k) * t.record.dt_s * 1e6);
        s.y.push_back(t.run.region_velocity[g][k]);
      }
      s.color = g;
      plot::Axes ax;
      ax.ylabel = "region " + std::to_string(g + 1) + " " + comp + " (m/s)";
      ax.xlabel = "time (us)";
      panels.push_back({ax, {s}});
    }
    plot::panels_plot(dir + "/" + prefix + name, "Mean " + comp + " velocity of the six regions, top to bottom", panels);
  };
  histories(r.p, "fig3_p_histories.png", "vertical");
  histories(r.s, "fig4_s_histories.png", "horizontal");
}

WaveReport run_wave_report(const std::string& scene, const std::vector<std::string>& sets, const std::string& out_dir,
                           bool frames) {
  const dem::Scene sc = dem::load_scene(scene, sets);
  std::cerr << "wave test on " << scene << "\n";
  if (frames) std::filesystem::create_directories(out_dir);
  WaveReport out{dem::run_wave_lab(sc, true, frames ? out_dir + "/wave" : ""), {}};
  std::cerr << out.result.p.run.plan.describe();
  out.json = wave_json(out.result);
  if (!out_dir.empty()) {
    write_wave_figures(out.result, out_dir, "");
    std::cerr << "figures in " << out_dir << "\n";
  }
  return out;
}

}  // namespace granlab::lab
