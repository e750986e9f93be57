#include "bench/tradeoffs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/timing.h"
#include "continuum/bench.h"
#include "continuum/material.h"
#include "core/data_dir.h"
#include "dem/labs/griffith.h"
#include "dem/scene/scene.h"
#include "dem/stable_step.h"
#include "dem/labs/wave_lab.h"
#include "lab/griffith_sweep.h"
#include "plot/plot.h"

namespace granlab::bench {

std::vector<std::size_t> pareto(const std::vector<double>& time, const std::vector<double>& error) {
  std::vector<std::size_t> front;
  for (std::size_t a = 0; a < time.size(); ++a) {
    bool dominated = false;
    for (std::size_t b = 0; b < time.size(); ++b)
      if (b != a && time[b] <= time[a] && error[b] <= error[a] && (time[b] < time[a] || error[b] < error[a]))
        dominated = true;
    if (!dominated) front.push_back(a);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) { return time[a] < time[b]; });
  return front;
}

namespace {

void tradeoff_plot(const std::string& path, const std::string& title, const std::string& what,
                   const std::vector<double>& time, const std::vector<double>& error) {
  plot::Series pts{time, error, "runs", plot::Series::Style::Markers, 0};
  plot::Series front;
  front.label = "Pareto front";
  front.style = plot::Series::Style::Line;
  front.color = 1;
  for (std::size_t k : pareto(time, error)) {
    front.x.push_back(time[k]);
    front.y.push_back(error[k]);
  }
  plot::Axes ax;
  ax.title = title;
  ax.xlabel = "wall time (s)";
  ax.ylabel = what;
  ax.logx = ax.logy = true;
  plot::line_plot(path, ax, {pts, front});
}

nlohmann::json rows_with_front(nlohmann::json rows, const std::vector<double>& t, const std::vector<double>& e) {
  std::vector<std::size_t> f = pareto(t, e);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k]["pareto"] = std::find(f.begin(), f.end(), k) != f.end();
  return rows;
}

}  // namespace

// Time step fraction against wave-speed error (lattice, analytic c_P) and energy error.
nlohmann::json dt_tradeoff(const std::string& out, int reps) {
  const std::string scene = data_path("scenes/lattice_wave.toml");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> t, e_speed, e_energy;
  for (double f : {0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.95}) {
    const dem::Scene sc = dem::load_scene(scene, {"time.dt_fraction=" + std::to_string(f), "sample.lattice.columns=60"});
    dem::WaveLabResult r;
    const double secs = median_seconds(reps, [&] { r = dem::run_wave_lab(sc); });
    const dem::Bonds& b = r.world.bonds;
    const double c_p = b.d0[0] * std::sqrt(b.kn[0] / r.world.p.m[0]);
    const double err = std::abs(r.p.speeds.spectrum_m_s / c_p - 1.0);
    // Plain energy swing after the drive: max relative deviation of T + U.
    const auto& L = r.p.run.ledger;
    double ref = 0, dev = 0;
    bool have = false;
    for (std::size_t k = 0; k < L.kinetic.size(); ++k) {
      if (r.p.run.time_s[k] <= 4e-6 + 1e-9) continue;
      const double E = L.kinetic[k] + L.bond[k];
      if (!have) ref = E, have = true;
      dev = std::max(dev, std::abs(E - ref));
    }
    const double eerr = have ? dev / ref : 0.0;
    rows.push_back({{"dt_fraction", f}, {"wall_s", secs}, {"wave_speed_error", err}, {"energy_error", eerr},
                    {"shadow_energy_drift", r.p.shadow_drift}});
    t.push_back(secs);
    e_speed.push_back(std::max(err, 1e-9));
    e_energy.push_back(std::max(eerr, 1e-12));
    std::fprintf(stderr, "  dt %.2f of stable: %.3f s, speed error %.2e, energy swing %.2e\n", f, secs, err, eerr);
  }
  if (!out.empty()) {
    tradeoff_plot(out + "/tradeoff_dt_speed.png", "Time step: wave-speed error against time", "|c/c_analytic - 1|", t,
                  e_speed);
    tradeoff_plot(out + "/tradeoff_dt_energy.png", "Time step: energy swing against time", "energy swing", t, e_energy);
  }
  return rows_with_front(rows, t, e_speed);
}

// Sample width against the boundary effect on the S speed (free sides of a lattice block).
nlohmann::json size_tradeoff(const std::string& out, int reps) {
  const std::string scene = data_path("scenes/lattice_wave.toml");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> t, e;
  for (int cols : {30, 60, 120, 200, 300}) {
    const dem::Scene sc = dem::load_scene(scene, {"sample.lattice.columns=" + std::to_string(cols)});
    dem::WaveLabResult r;
    const double secs = median_seconds(reps, [&] { r = dem::run_wave_lab(sc); });
    const dem::Bonds& b = r.world.bonds;
    const double c_s = r.world.p.r[0] * std::sqrt(2.0 * b.ks[0] / r.world.p.m[0]);
    const double err = std::abs(r.s.speeds.spectrum_m_s / c_s - 1.0);
    rows.push_back({{"columns", cols}, {"rows", 30}, {"particles", r.n_particles}, {"wall_s", secs},
                    {"s_speed_error", err}});
    t.push_back(secs);
    e.push_back(std::max(err, 1e-9));
    std::fprintf(stderr, "  %d x 30 lattice: %.3f s, S-speed boundary error %.2e\n", cols, secs, err);
  }
  if (!out.empty()) tradeoff_plot(out + "/tradeoff_size.png", "Sample width: S-speed boundary effect against time", "|c_s/c_analytic - 1|", t, e);
  return rows_with_front(rows, t, e);
}

// Loading rate of the explicit tensile test against its strength error (the static path
// is the rate-free reference).
nlohmann::json rate_tradeoff(const std::string& out) {
  const dem::GriffithSpec s = dem::paper_spec();
  const dem::CrackLaw law;
  const dem::StrengthResult ref = dem::static_strength(s, dem::CrackSet::Flat, 5, law);
  dem::World w = dem::build_tensile_sample(s);
  const dem::StableStep st = dem::stable_step(w.p, w.bonds);
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> t, e;
  for (double steps : {1250.0, 2500.0, 5000.0, 10000.0, 20000.0}) {
    const dem::DynamicOptions o = lab::pull_to_load(ref.load_m, steps, st.dt_stable_s);
    dem::DynamicResult d;
    const double secs = median_seconds(1, [&] { d = dem::dynamic_strength(s, dem::CrackSet::Flat, 5, law, o); });
    const double err = d.strength_Pa > 0 ? std::abs(d.strength_Pa / ref.strength_Pa - 1.0) : 1.0;
    rows.push_back({{"steps_to_static_strength", steps}, {"pull_m_s", o.pull_m_s}, {"wall_s", secs},
                    {"strength_error", err}});
    t.push_back(secs);
    e.push_back(std::max(err, 1e-9));
    std::fprintf(stderr, "  pull over %.0f steps: %.3f s, strength error %.2e\n", steps, secs, err);
  }
  if (!out.empty()) tradeoff_plot(out + "/tradeoff_rate.png", "Loading rate: strength error against time", "|sigma/sigma_static - 1|", t, e);
  return rows_with_front(rows, t, e);
}

// The continuum's explicit kernel (ns per element update) and its mesh trade-off.
nlohmann::json continuum_bench(const std::string& out, bool quick, nlohmann::json& tradeoff) {
  nlohmann::json rows = nlohmann::json::array();
  const std::vector<int> sides = quick ? std::vector<int>{16, 64} : std::vector<int>{16, 64, 256};
  for (int side : sides)
    for (int threads : {1, 2}) {
      const double ns = continuum::ns_per_element_update(side, side, quick ? 3 : 20, threads);
      rows.push_back({{"elements", 4 * side * side}, {"threads", threads}, {"ns_per_element_update", ns}});
      std::fprintf(stderr, "  continuum %7d elements, %d thread(s): %6.2f ns/element update\n", 4 * side * side,
                   threads, ns);
    }
  const continuum::PlaneElasticity mat = continuum::isotropic(3.0e9, 0.27, 1670.0, continuum::Plane::kStrain);
  std::vector<double> t, e;
  tradeoff = nlohmann::json::array();
  for (const auto& m : continuum::mesh_tradeoff(mat, {4, 10, 20, 40, 80})) {
    tradeoff.push_back({{"elements_per_wavelength", m.elements_per_wavelength}, {"wave_speed_error", m.error},
                        {"wall_s", m.seconds}});
    t.push_back(std::max(m.seconds, 1e-6));
    e.push_back(std::max(std::abs(m.error), 1e-9));
    std::fprintf(stderr, "  continuum %d elements per wavelength: error %.2e, %.4f s\n", m.elements_per_wavelength,
                 m.error, m.seconds);
  }
  if (!out.empty())
    tradeoff_plot(out + "/tradeoff_mesh.png", "Continuum mesh: P-speed error against time", "|c/c_l - 1|", t, e);
  tradeoff = rows_with_front(tradeoff, t, e);
  return rows;
}

}  // namespace granlab::bench
