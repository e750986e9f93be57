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
#include "compare/demo_report.h"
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

}  // namespace

void write_demo_laws(const std::string& out, const std::string& compare_dir, const Law& plane_law) {
  write_law(out + "/law.json", read_law(compare_dir + "/law_wave.json"));
  write_law(out + "/law_plane_wave.json", plane_law);
}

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

  std::cerr << "[3/6] a quick Ceres fit, the speeds read as plane-wave speeds (not the law: step 6 fits it)\n";
  const calibrate::ElasticCalibration cal = calibrate::calibrate_elastic(csv);
  summary["law_plane_wave"] = law_to_json(cal.law);

  std::cerr << "[4/6] the continuum solver on the same block with that fit\n";
  const dem::Scene sc = dem::load_scene(scene);
  const dem::WaveLabResult dem_r = dem::run_wave_lab(sc);
  const ContinuumWaves c = continuum_waves(cal.law, dem_r, sc.drives[0].until_s);

  std::cerr << "[5/6] DEM against continuum\n";
  overlay(out + "/overlay_p.png", "P wave: DEM (solid) against continuum (dashed), six regions", dem_r.p.record, c.p.record);
  overlay(out + "/overlay_s.png", "S wave: DEM (solid) against continuum (dashed), six regions", dem_r.s.record, c.s.record);
  summary["compare"] = {
      {"wave",
       {{"dem", {{"c_l_m_s", dem_r.physical.c_l_m_s}, {"c_s_m_s", dem_r.physical.c_s_m_s}}},
        {"continuum", {{"c_l_m_s", c.ep.arrival_m_s}, {"c_s_m_s", c.es.arrival_m_s}}},
        {"dem_spectrum", {{"c_l_m_s", dem_r.spectral.c_l_m_s}, {"c_s_m_s", dem_r.spectral.c_s_m_s}}},
        {"continuum_spectrum", {{"c_l_m_s", c.ep.spectrum_m_s}, {"c_s_m_s", c.es.spectrum_m_s}}}}}};
  std::cerr << "[6/6] end to end: the law through the continuum, against experiments it never saw (granlab compare)\n";
  CompareOptions copt;
  copt.out = out + "/compare";
  const json e2e = run_compare(copt);
  write_demo_laws(out, copt.out, cal.law);
  summary["law"] = e2e["laws"]["wave"];
  summary["end_to_end"] = e2e["agreement"];
  summary["sample_trim"] = e2e["sample_trim"];

  DemoResults res{t1, summary["law_plane_wave"], summary["compare"], e2e, std::size_t(kDemoSeeds), sc.bond.E_Pa,
                  lab::load_paper_table1().at("E_Pa_baseline").get<double>()};
  const SampleModulus m = sample_modulus(t1["cases"][0], res.bond_E_Pa);
  summary["test1_E"] = {{"bond_E_Pa", res.bond_E_Pa}, {"paper_E_Pa", res.paper_E_Pa},
                        {"paper_convention_E_Pa", m.paper_convention_E_Pa},
                        {"paper_convention_over_E_b", m.paper_convention_over_E_b},
                        {"physical_E_Pa", m.physical_E_Pa}, {"physical_over_E_b", m.physical_over_E_b}};
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary["wall_s"] = res.wall_s;
  output::write_text(out + "/summary.json", summary.dump(2) + "\n");

  const std::string report = demo_report(res);
  output::write_text(out + "/report.md", report);
  std::cerr << demo_outputs(out, res.wall_s);
  return report;
}

}  // namespace granlab::compare
