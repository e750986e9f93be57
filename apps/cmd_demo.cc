// granlab demo [--out DIR]: the whole pipeline on the shipped data, in order.
//   1. the paper's sample and Table 1 (Figs. 2-4)
//   2. wave tests on several packings of the same recipe (seeds) -> CSV
//   3. Ceres fit of nu, E/rho, E with standard errors -> the law file
//   4. the continuum solver on the same block with the fitted law (P and S)
//   5. DEM against continuum: speeds and the six region histories overlaid, a report
//   6. the end-to-end check where the law was not fitted (apps/compare.h) -> compare/
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/commands.h"
#include "core/data_dir.h"
#include "apps/compare.h"
#include "lab/table1.h"
#include "lab/wave_report.h"
#include "calibrate/elastic.h"
#include "calibrate/law.h"
#include "continuum/experiments.h"
#include "continuum/scene.h"
#include "dem/scene.h"
#include "plot/plot.h"

namespace granlab::app {

namespace {

namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) { calibrate::write_file_atomic(path, text); }

// Step 2: wave tests on `seeds` packings; returns the CSV path.
std::string packings_csv(const std::string& scene, const std::string& out, int seeds, nlohmann::json& log) {
  std::string csv = "# DEM wave tests of data/scenes/paper_wave.toml, physical (arrival) speeds\n"
                    "c_l_m_s,c_s_m_s,rho_bulk_kg_m3,seed\n";
  for (int seed = 1; seed <= seeds; ++seed) {
    const dem::WaveLabResult r = dem::run_wave_lab(dem::load_scene(scene, {"sample.deposit.seed=" + std::to_string(seed)}));
    std::cerr << "  seed " << seed << ": c_l " << r.physical.c_l_m_s << " m/s, c_s " << r.physical.c_s_m_s << " m/s, "
              << r.n_bonds << " bonds\n";
    csv += std::to_string(r.physical.c_l_m_s) + "," + std::to_string(r.physical.c_s_m_s) + "," +
           std::to_string(r.rho_bulk_kg_m3) + "," + std::to_string(seed) + "\n";
    log["packings"].push_back({{"seed", seed}, {"c_l_m_s", r.physical.c_l_m_s}, {"c_s_m_s", r.physical.c_s_m_s},
                               {"n_bonds", r.n_bonds}, {"porosity", r.porosity}});
  }
  const std::string path = out + "/elastic_waves.csv";
  write_text(path, csv);
  return path;
}

// Step 5 helper: DEM (solid) against continuum (dashed), one panel per region.
void overlay(const std::string& path, const std::string& title, const dem::WaveTest& d,
             const continuum::WaveRun& c) {
  std::vector<std::pair<plot::Axes, std::vector<plot::Series>>> panels;
  const std::size_t n = std::min(d.record.velocity.size(), c.record.velocity.size());
  for (int g = int(n) - 1; g >= 0; --g) {
    plot::Series sd, sc;
    sd.label = "DEM";
    sc.label = "continuum";
    sc.style = plot::Series::Style::Dashed;
    sd.color = 0;
    sc.color = 1;
    for (std::size_t k = 0; k < d.record.velocity[g].size(); ++k) {
      sd.x.push_back(double(k) * d.record.dt_s * 1e6);
      sd.y.push_back(d.record.velocity[g][k]);
    }
    for (std::size_t k = 0; k < c.record.velocity[g].size(); ++k) {
      sc.x.push_back(double(k) * c.record.dt_s * 1e6);
      sc.y.push_back(c.record.velocity[g][k]);
    }
    plot::Axes ax;
    ax.ylabel = "region " + std::to_string(g + 1) + " (m/s)";
    ax.xlabel = "time (us)";
    if (g != int(n) - 1) {
      sd.label.clear();
      sc.label.clear();
    }
    panels.push_back({ax, {sd, sc}});
  }
  plot::panels_plot(path, title, panels);
}

void run_demo(const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(out);
  const std::string scene = data_path("scenes/paper_wave.toml");
  nlohmann::json summary;

  std::cerr << "[1/6] the paper's sample and Table 1\n";
  const nlohmann::json t1 = lab::run_table1(scene, out, true);
  write_text(out + "/table1.json", t1.dump(2) + "\n");
  summary["table1"] = t1;

  std::cerr << "[2/6] wave tests on four packings (seeds 1-4)\n";
  const std::string csv = packings_csv(scene, out, 4, summary);

  std::cerr << "[3/6] Ceres fit of the elastic constants -> law file\n";
  const calibrate::ElasticData data = calibrate::read_elastic_csv(csv);
  const calibrate::ElasticFit fit = calibrate::fit_elastic(data.rows);
  calibrate::Law law = calibrate::law_from_fit(fit, calibrate::make_provenance(csv, "elastic", data.seeds));
  const std::string law_path = out + "/law.json";
  calibrate::write_law(law_path, law);
  summary["law"] = calibrate::law_to_json(law);

  std::cerr << "[4/6] the continuum solver on the same block with the fitted law\n";
  const dem::WaveLabResult dem_r = dem::run_wave_lab(dem::load_scene(scene));
  const continuum::Law claw = continuum::read_law(law_path);
  const std::string cscene = data_path("continuum/wave_p.toml");
  const std::vector<std::string> geo = {"geometry.width_m=" + std::to_string(dem_r.width_m),
                                        "geometry.height_m=" + std::to_string(dem_r.length_m),
                                        "drive.duration_s=" + std::to_string(dem::load_scene(scene).drives[0].until_s),
                                        "time.duration_s=" + std::to_string(dem_r.p.run.time_s.back())};
  std::vector<std::string> geo_s = geo;
  geo_s.push_back("experiment.kind=wave_s");
  const continuum::WaveRun cp = continuum::run_wave(claw, continuum::read_scene(cscene, geo));
  const continuum::WaveRun cs = continuum::run_wave(claw, continuum::read_scene(cscene, geo_s));
  const analysis::WaveSpeeds ep = analysis::estimate_wave_speeds(cp.record), es = analysis::estimate_wave_speeds(cs.record);

  std::cerr << "[5/6] DEM against continuum\n";
  overlay(out + "/overlay_p.png", "P wave: DEM (solid) against continuum (dashed), six regions", dem_r.p, cp);
  overlay(out + "/overlay_s.png", "S wave: DEM (solid) against continuum (dashed), six regions", dem_r.s, cs);
  summary["compare"] = {
      {"wave",
       {{"dem", {{"c_l_m_s", dem_r.physical.c_l_m_s}, {"c_s_m_s", dem_r.physical.c_s_m_s}}},
        {"continuum", {{"c_l_m_s", ep.arrival_m_s}, {"c_s_m_s", es.arrival_m_s}}},
        {"dem_spectrum", {{"c_l_m_s", dem_r.spectral.c_l_m_s}, {"c_s_m_s", dem_r.spectral.c_s_m_s}}},
        {"continuum_spectrum", {{"c_l_m_s", ep.spectrum_m_s}, {"c_s_m_s", es.spectrum_m_s}}}}}};
  std::cerr << "[6/6] end to end: the law against experiments it never saw (granlab compare)\n";
  CompareOptions copt;
  copt.out = out + "/compare";
  const nlohmann::json e2e = run_compare(copt);
  summary["end_to_end"] = e2e["agreement"];
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary["wall_s"] = wall;
  write_text(out + "/summary.json", summary.dump(2) + "\n");

  char buf[4096];
  const auto& c1 = t1["cases"][0];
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
                dem_r.n_particles, dem_r.n_bonds, dem_r.porosity, dem_r.height_m * 1e3,
                c1["estimators"]["paper_convention"]["c_l_m_s"].get<double>(),
                c1["estimators"]["paper_convention"]["c_s_m_s"].get<double>(),
                c1["estimators"]["paper_convention"]["nu"].get<double>(),
                c1["estimators"]["paper_convention"]["E_over_rho_m2_s2"].get<double>(), dem_r.physical.c_l_m_s,
                dem_r.physical.c_s_m_s, dem_r.physical.nu, dem_r.physical.E_over_rho_m2_s2, dem_r.E_Pa,
                100.0 * dem_r.E_Pa / 20e9, fit.n_rows, fit.nu ? fit.nu->value : NAN,
                fit.nu && fit.nu->sigma ? *fit.nu->sigma : NAN, fit.E_Pa ? fit.E_Pa->value : NAN,
                fit.E_Pa && fit.E_Pa->sigma ? *fit.E_Pa->sigma : NAN, fit.rho_bulk_kg_m3.value,
                dem_r.physical.c_l_m_s, dem_r.physical.c_s_m_s, dem_r.spectral.c_l_m_s, dem_r.spectral.c_s_m_s,
                ep.arrival_m_s, es.arrival_m_s, ep.spectrum_m_s, es.spectrum_m_s, wall);
  // The end-to-end check fits the law through the continuum instead (compare/law_wave.json):
  // its numbers, and what the continuum with it reads on the same block.
  const nlohmann::json& lw = e2e["laws"]["wave"];
  const nlohmann::json& w1 = e2e["wave"];
  char e2e_buf[2048];
  std::snprintf(e2e_buf, sizeof e2e_buf,
                "\n## End to end (`compare/report.md`)\n\nThe law fitted through the continuum on the DEM block, "
                "read by the spectrum (the long-wave limit; `compare/law_wave.json`): nu = %.4f, E = %.4g Pa. With it "
                "the continuum reads c_l %.0f, c_s %.0f m/s on the same block (DEM %.0f, %.0f). Predictions the law never "
                "saw: twice as tall (mean of the seeds) c_l %+.1f %%, c_s %+.1f %%; quasi-static stiffness %+.1f %%; "
                "8 x 59 strength, Griffith law with a0, up to %+.1f %%, point-stress law within %.1f %%.\n",
                lw.value("nu", NAN), lw.value("E_Pa", NAN), w1["continuum"]["c_l_m_s"].get<double>(),
                w1["continuum"]["c_s_m_s"].get<double>(), w1["dem"]["c_l_m_s"].get<double>(),
                w1["dem"]["c_s_m_s"].get<double>(), 100 * e2e["agreement"]["wave_tall_c_l"].get<double>(),
                100 * e2e["agreement"]["wave_tall_c_s"].get<double>(), 100 * e2e["agreement"]["static_stiffness"].get<double>(),
                100 * e2e["agreement"]["paper_flat_N_ge_6_max_abs"].get<double>(),
                100 * e2e["agreement"].value("paper_flat_point_stress_max_abs", NAN));
  write_text(out + "/report.md", std::string(buf) + e2e_buf);
  std::cerr << "\ndemo done in " << wall << " s. Outputs in " << out << ":\n"
            << "  report.md          the numbers, in short\n"
            << "  summary.json       everything, for scripts\n"
            << "  table1.json        Table 1 beside the paper\n"
            << "  fig2_sample.png    the sample and its bonds (paper Fig. 2)\n"
            << "  fig3_p_histories.png, fig4_s_histories.png   region velocities (paper Figs. 3-4)\n"
            << "  elastic_waves.csv  wave speeds of four packings\n"
            << "  law.json           the fitted constitutive law (with standard errors and provenance)\n"
            << "  overlay_p.png, overlay_s.png   DEM against continuum, region by region\n"
            << "  compare/           the end-to-end check: report.md, compare.json, overlays, strength plots\n";
  std::cout << buf << e2e_buf;
}

}  // namespace

void register_demo(CLI::App& app) {
  auto out = std::make_shared<std::string>("out/demo");
  auto* cmd = app.add_subcommand("demo", "The whole pipeline on the shipped data: the main job");
  cmd->add_option("--out", *out, "output directory (default out/demo)");
  cmd->callback([out] { run_demo(*out); });
}

}  // namespace granlab::app
