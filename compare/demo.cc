#include "compare/demo.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "analysis/wave_estimators.h"
#include "calibrate/elastic.h"
#include "calibrate/law.h"
#include "compare/compare.h"
#include "compare/wave_check.h"
#include "continuum/experiments.h"
#include "continuum/scene.h"
#include "core/data_dir.h"
#include "core/output.h"
#include "core/parallel.h"
#include "core/law.h"
#include "dem/scene/scene.h"
#include "dem/labs/wave_lab.h"
#include "lab/table1.h"

namespace granlab::compare {

namespace {

using nlohmann::json;

// Step 2's packings, seeds 1-4: with 3 rows or more the fit weighs them by their sample
// covariance (calibrate/elastic.h).
constexpr int kDemoSeeds = 4;
// E_b, the bond material's Young's modulus in the paper's sample (bond.E_Pa of
// data/scenes/paper_wave.toml): the report gives the sample's E as a fraction of it, as the
// paper does (14.6 %).
constexpr double kBondE_Pa = 20e9;

// Step 2: wave tests on `seeds` packings; returns the CSV path.
std::string packings_csv(const std::string& scene, const std::string& out, int seeds, json& log) {
  std::string csv = "# DEM wave tests of data/scenes/paper_wave.toml, physical (arrival) speeds\n"
                    "c_l_m_s,c_s_m_s,rho_bulk_kg_m3,seed\n";
  // Side by side on the threads (each run is small), read in seed order.
  const std::vector<dem::WaveLabResult> runs = parallel::map<dem::WaveLabResult>(std::size_t(seeds), [&](std::size_t i) {
    return dem::run_wave_lab(dem::load_scene(scene, {"sample.deposit.seed=" + std::to_string(i + 1)}));
  });
  for (int seed = 1; seed <= seeds; ++seed) {
    const dem::WaveLabResult& r = runs[std::size_t(seed - 1)];
    std::cerr << "  seed " << seed << ": c_l " << r.physical.c_l_m_s << " m/s, c_s " << r.physical.c_s_m_s << " m/s, "
              << r.n_bonds << " bonds\n";
    csv += std::to_string(r.physical.c_l_m_s) + "," + std::to_string(r.physical.c_s_m_s) + "," +
           std::to_string(r.rho_bulk_kg_m3) + "," + std::to_string(seed) + "\n";
    log["packings"].push_back({{"seed", seed}, {"c_l_m_s", r.physical.c_l_m_s}, {"c_s_m_s", r.physical.c_s_m_s},
                               {"n_bonds", r.n_bonds}, {"porosity", r.porosity}});
  }
  const std::string path = out + "/elastic_waves.csv";
  output::write_text(path, csv);
  return path;
}

// Step 4: the continuum's P and S tests on the seed-1 sample's block with the fitted law.
struct ContinuumWaves {
  continuum::WaveRun p, s;
  analysis::WaveSpeeds ep, es;  // the shared estimators on each
};

ContinuumWaves continuum_waves(const Law& law, const dem::WaveLabResult& d, double drive_s) {
  const std::string cscene = data_path("continuum/wave_p.toml");
  // The block as the demo has always set it: std::to_string's 6 decimals (micrometres and
  // microseconds), so its numbers stay those of earlier runs.
  const std::vector<std::string> geo = {"geometry.width_m=" + std::to_string(d.width_m),
                                        "geometry.height_m=" + std::to_string(d.length_m),
                                        "drive.duration_s=" + std::to_string(drive_s),
                                        "time.duration_s=" + std::to_string(d.p.run.time_s.back())};
  std::vector<std::string> geo_s = geo;
  geo_s.push_back("experiment.kind=wave_s");
  ContinuumWaves c;
  c.p = continuum::run_wave(law, continuum::read_scene(cscene, geo));
  c.s = continuum::run_wave(law, continuum::read_scene(cscene, geo_s));
  c.ep = analysis::estimate_wave_speeds(c.p.record);
  c.es = analysis::estimate_wave_speeds(c.s.record);
  return c;
}

// The report's first part: the paper's sample, the fitted law, DEM against continuum.
std::string pipeline_report(const json& t1, const dem::WaveLabResult& d, const calibrate::ElasticFit& fit,
                            const ContinuumWaves& c, double wall_s) {
  char buf[4096];
  const auto& c1 = t1["cases"][0];
  const json& paper = c1["estimators"]["paper_convention"];
  std::snprintf(buf, sizeof buf,
                "# granlab demo\n\n"
                "## The paper's sample (Table 1, test 1)\n\n"
                "%zu disks, %zu bonds (paper 397), porosity %.3f (paper 0.369), height %.1f mm.\n\n"
                "| | c_l (m/s) | c_s (m/s) | nu | E/rho (m2/s2) |\n|---|---|---|---|---|\n"
                "| granlab, paper's convention (2 L cycles / time) | %.0f | %.0f | %.3f | %.3g |\n"
                "| paper | 1480 | 830 | 0.271 | 1.75e6 |\n"
                "| granlab, physical (arrival) | %.0f | %.0f | %.3f | %.3g |\n\n"
                "E = %.3g Pa = %.1f %% of E_b (paper: 14.6 %%, in its convention).\n\n"
                "## Fitted law (Ceres, %d packings, speeds read as plane-wave speeds, Eqs. 2-3)\n\nnu = %.4f +- %.4f, "
                "E = %.4g +- %.2g Pa, rho_bulk = %.1f kg/m3 (`law.json`).\n\n"
                "## DEM against continuum (same block, that law)\n\n"
                "| | c_l arrival | c_s arrival | c_l spectrum | c_s spectrum |\n|---|---|---|---|---|\n"
                "| DEM | %.0f | %.0f | %.0f | %.0f |\n| continuum | %.0f | %.0f | %.0f | %.0f |\n\n"
                "Region histories overlaid: `overlay_p.png`, `overlay_s.png`. Figures 2-4: `fig2_sample.png`, "
                "`fig3_p_histories.png`, `fig4_s_histories.png`.\n\nWall time %.1f s.\n",
                d.n_particles, d.n_bonds, d.porosity, d.height_m * 1e3, paper["c_l_m_s"].get<double>(),
                paper["c_s_m_s"].get<double>(), paper["nu"].get<double>(), paper["E_over_rho_m2_s2"].get<double>(),
                d.physical.c_l_m_s, d.physical.c_s_m_s, d.physical.nu, d.physical.E_over_rho_m2_s2, d.E_Pa,
                100.0 * d.E_Pa / kBondE_Pa, fit.n_rows, fit.nu ? fit.nu->value : NAN,
                fit.nu && fit.nu->sigma ? *fit.nu->sigma : NAN, fit.E_Pa ? fit.E_Pa->value : NAN,
                fit.E_Pa && fit.E_Pa->sigma ? *fit.E_Pa->sigma : NAN, fit.rho_bulk_kg_m3.value, d.physical.c_l_m_s,
                d.physical.c_s_m_s, d.spectral.c_l_m_s, d.spectral.c_s_m_s, c.ep.arrival_m_s, c.es.arrival_m_s,
                c.ep.spectrum_m_s, c.es.spectrum_m_s, wall_s);
  return buf;
}

// The report's second part: the end-to-end check fits the law through the continuum instead
// (compare/law_wave.json): its numbers, and what the continuum with it reads on the same block.
std::string end_to_end_report(const json& e2e) {
  const json& lw = e2e["laws"]["wave"];
  const json& w1 = e2e["wave"];
  const json& ag = e2e["agreement"];
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "\n## End to end (`compare/report.md`)\n\nThe law fitted through the continuum on the DEM block, "
                "read by the spectrum (the long-wave limit; `compare/law_wave.json`): nu = %.4f, E = %.4g Pa. With it "
                "the continuum reads c_l %.0f, c_s %.0f m/s on the same block (DEM %.0f, %.0f). Predictions the law never "
                "saw: twice as tall (mean of the seeds) c_l %+.1f %%, c_s %+.1f %%; quasi-static stiffness %+.1f %%; "
                "8 x 59 strength, Griffith law with a0, up to %+.1f %%, point-stress law within %.1f %%.\n",
                lw.value("nu", NAN), lw.value("E_Pa", NAN), w1["continuum"]["c_l_m_s"].get<double>(),
                w1["continuum"]["c_s_m_s"].get<double>(), w1["dem"]["c_l_m_s"].get<double>(),
                w1["dem"]["c_s_m_s"].get<double>(), 100 * ag["wave_tall_c_l"].get<double>(),
                100 * ag["wave_tall_c_s"].get<double>(), 100 * ag["static_stiffness"].get<double>(),
                100 * ag["paper_flat_N_ge_6_max_abs"].get<double>(), 100 * ag.value("paper_flat_point_stress_max_abs", NAN));
  return buf;
}

void print_outputs(const std::string& out, double wall_s) {
  std::cerr << "\ndemo done in " << wall_s << " s. Outputs in " << out << ":\n"
            << "  report.md          the numbers, in short\n"
            << "  summary.json       everything, for scripts\n"
            << "  table1.json        Table 1 beside the paper\n"
            << "  fig2_sample.png    the sample and its bonds (paper Fig. 2)\n"
            << "  fig3_p_histories.png, fig4_s_histories.png   region velocities (paper Figs. 3-4)\n"
            << "  elastic_waves.csv  wave speeds of four packings\n"
            << "  law.json           the fitted constitutive law (with standard errors and provenance)\n"
            << "  overlay_p.png, overlay_s.png   DEM against continuum, region by region\n"
            << "  compare/           the end-to-end check: report.md, compare.json, overlays, strength plots\n";
}

}  // namespace

std::string run_demo(const DemoOptions& opt) {
  const std::string& out = opt.out;
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::create_directories(out);
  const std::string scene = data_path("scenes/paper_wave.toml");
  json summary;

  std::cerr << "[1/6] the paper's sample and Table 1\n";
  const json t1 = lab::run_table1(scene, out, true);
  output::write_text(out + "/table1.json", t1.dump(2) + "\n");
  summary["table1"] = t1;

  std::cerr << "[2/6] wave tests on four packings (seeds 1-4)\n";
  const std::string csv = packings_csv(scene, out, kDemoSeeds, summary);

  std::cerr << "[3/6] Ceres fit of the elastic constants -> law file\n";
  const calibrate::ElasticCalibration cal = calibrate::calibrate_elastic(csv);
  write_law(out + "/law.json", cal.law);
  summary["law"] = law_to_json(cal.law);

  std::cerr << "[4/6] the continuum solver on the same block with the fitted law\n";
  const dem::WaveLabResult dem_r = dem::run_wave_lab(dem::load_scene(scene));
  const ContinuumWaves c = continuum_waves(cal.law, dem_r, dem::load_scene(scene).drives[0].until_s);

  std::cerr << "[5/6] DEM against continuum\n";
  overlay(out + "/overlay_p.png", "P wave: DEM (solid) against continuum (dashed), six regions", dem_r.p.record, c.p.record);
  overlay(out + "/overlay_s.png", "S wave: DEM (solid) against continuum (dashed), six regions", dem_r.s.record, c.s.record);
  summary["compare"] = {
      {"wave",
       {{"dem", {{"c_l_m_s", dem_r.physical.c_l_m_s}, {"c_s_m_s", dem_r.physical.c_s_m_s}}},
        {"continuum", {{"c_l_m_s", c.ep.arrival_m_s}, {"c_s_m_s", c.es.arrival_m_s}}},
        {"dem_spectrum", {{"c_l_m_s", dem_r.spectral.c_l_m_s}, {"c_s_m_s", dem_r.spectral.c_s_m_s}}},
        {"continuum_spectrum", {{"c_l_m_s", c.ep.spectrum_m_s}, {"c_s_m_s", c.es.spectrum_m_s}}}}}};
  std::cerr << "[6/6] end to end: the law against experiments it never saw (granlab compare)\n";
  CompareOptions copt;
  copt.out = out + "/compare";
  const json e2e = run_compare(copt);
  summary["end_to_end"] = e2e["agreement"];
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary["wall_s"] = wall;
  output::write_text(out + "/summary.json", summary.dump(2) + "\n");

  const std::string report = pipeline_report(t1, dem_r, cal.fit, c, wall) + end_to_end_report(e2e);
  output::write_text(out + "/report.md", report);
  print_outputs(out, wall);
  return report;
}

}  // namespace granlab::compare
