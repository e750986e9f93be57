#include "apps/compare.h"
#include "core/data_dir.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analysis/wave_estimators.h"
#include "calibrate/continuum_fit.h"
#include "calibrate/orthotropic_fit.h"
#include "calibrate/elastic.h"
#include "calibrate/griffith.h"
#include "calibrate/lattice.h"
#include "calibrate/law.h"
#include "continuum/experiments.h"
#include "continuum/scene.h"
#include "dem/griffith.h"
#include "dem/scene.h"
#include "dem/uniaxial.h"
#include "dem/wave_lab.h"
#include "plot/plot.h"

namespace granlab::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Continuum wave and static meshes: 0.5 mm elements (4 per disk diameter). On the paper's
// block the arrival readings at 0.5 mm are within 0.3 % (c_l) and 0.1 % (c_s) of those at
// 0.25 mm when the band boundaries lie on node rows (calibrate::wave_setup); 1 mm is 2 % low on c_l.
constexpr double kElementSize_m = 0.5e-3;
// The through-the-continuum fit reads a shorter record than the DEM's (the arrival estimator
// needs the first transit only): this many S transits of the block at the DEM's mean c_s. The
// same-sample check below repeats the fitted law on the full record.
constexpr double kFitRecordTransits = 6.0;
// The spectrum fit reads the long-wave ringing, which 1 mm cells resolve: the fitted law's
// spectrum speeds at 1 mm are within 0.02 % (c_l) and 0.08 % (c_s) of those at 0.5 mm on the
// paper block (`granlab continuum law_wave.json data/continuum/wave_p.toml --set geometry.nx=42
// --set geometry.ny=36` against nx=84, ny=66), at a quarter of the cost.
constexpr double kSpectrumFitElement_m = 1e-3;

std::string kv(const std::string& key, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string t = buf;
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // a TOML float, not an integer
  return key + "=" + t;
}
std::string kv(const std::string& key, int v) { return key + "=" + std::to_string(v); }

double rel(double pred, double ref) { return (pred - ref) / ref; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}


// ---------------------------------------------------------------------------------------
// 1. The wave sample: E, nu from `seeds` packings, through the continuum.
//
// Two readings of the same records (calibrate::WaveReading). The law the checks use is the
// spectrum one: 4 L / T of the block's fundamental ringing is the long-wave limit, which is
// what a dispersion-free continuum (and a static test) carries. The arrival regression of
// the first front is a short-wavelength reading (the 2 us pulse is two spacings long) and on
// the dispersive packing it lags; its law is kept beside, as is the plane-wave law (Eqs. 2-3).
constexpr calibrate::WaveReading kLawReading = calibrate::WaveReading::kSpectrum;

struct WaveFit {
  calibrate::Law law;            // spectrum through the continuum (the law the checks use)
  calibrate::Law arrival_law;    // arrival through the continuum (session 2's law)
  calibrate::Law plane_law;      // Eqs. 2-3, the arrival speeds read as plane-wave speeds (before issue 6)
  calibrate::Law orthotropic_law;  // C11..C66 from the spectrum along and across the deposition
  std::string law_path, arrival_law_path, plane_law_path, orthotropic_law_path;
  calibrate::ContinuumElasticFit fit, arrival_fit;
  calibrate::ContinuumOrthotropicFit orthotropic_fit;
  dem::WaveLabResult seed1;  // the sample the "same test" comparison uses
  json packings = json::array();
};

// One through-the-continuum fit of `rows` (read as `reading`), written to out/law_<name>.json.
calibrate::ContinuumElasticFit fit_through(const std::vector<calibrate::WaveMeasurement>& rows,
                                          const calibrate::ContinuumWaveSetup& setup, const std::string& csv_path,
                                          const std::vector<long long>& seeds, const std::string& law_path,
                                          const calibrate::ElasticFit& plane, calibrate::Law& law) {
  calibrate::ContinuumElasticFit fit = calibrate::fit_elastic_through_continuum(rows, setup);
  if (!fit.nu || !fit.E_Pa)
    throw std::runtime_error(std::string("compare: the elastic fit through the continuum (") +
                             calibrate::to_string(setup.reading) + ") determined nothing: " +
                             (fit.summary.diagnostics.empty() ? std::string("?") : fit.summary.diagnostics.back()));
  law = calibrate::law_from_fit(fit, calibrate::make_provenance(csv_path, "elastic_continuum", seeds));
  law.provenance.fits["elastic"] = calibrate::fit_to_json(plane);
  calibrate::write_law(law_path, law);
  std::fprintf(stderr, "  through the continuum (%s): E %.4g +- %.2g Pa, nu %.4f +- %.2g (%d continuum runs, %.1f s)\n",
               calibrate::to_string(setup.reading), fit.E_Pa->value, fit.E_Pa->sigma.value_or(NAN), fit.nu->value,
               fit.nu->sigma.value_or(NAN), fit.continuum_runs, fit.wall_s);
  return fit;
}

WaveFit fit_wave_law(const std::string& scene, const std::string& out, int seeds, double drive_s) {
  WaveFit f;
  const std::string head = "c_l_m_s,c_s_m_s,rho_bulk_kg_m3,seed\n";
  std::string csv = "# DEM wave tests of data/scenes/paper_wave.toml, physical (arrival) speeds, front moving with the drive\n" + head;
  std::string csv_spectrum = "# DEM wave tests of data/scenes/paper_wave.toml, physical speeds 4 L / T (spectrum)\n" + head;
  double mean_length = 0, width = 0, duration = 0, across_length = 0, across_width = 0;
  std::vector<calibrate::WaveMeasurement> across;
  for (int seed = 1; seed <= seeds; ++seed) {
    const dem::Scene sc = dem::load_scene(scene, {"sample.deposit.seed=" + std::to_string(seed)});
    dem::WaveLabResult r = dem::run_wave_lab(sc);
    // The same tests across the deposition direction: the sample turned, its wall the base.
    const dem::WaveLabResult t = dem::run_wave_tests(dem::turned_sample(r.world), sc);
    across.push_back({t.p.speeds.spectrum_m_s, t.s.speeds.spectrum_m_s, r.rho_bulk_kg_m3});
    across_length += t.length_m / seeds;
    across_width += t.width_m / seeds;
    // The same reading as the continuum's (calibrate::read_record, FrontSign::kDrive).
    const analysis::WaveSpeeds p = calibrate::read_record(r.p.record, -1.0, calibrate::FrontSign::kDrive);
    const analysis::WaveSpeeds s = calibrate::read_record(r.s.record, +1.0, calibrate::FrontSign::kDrive);
    std::fprintf(stderr,
                 "  seed %d: arrival c_l %.0f, c_s %.0f m/s; spectrum c_l %.0f, c_s %.0f m/s; across (spectrum) c_l %.0f, "
                 "c_s %.0f m/s; %zu bonds\n",
                 seed, p.arrival_m_s, s.arrival_m_s, p.spectrum_m_s, s.spectrum_m_s, t.p.speeds.spectrum_m_s,
                 t.s.speeds.spectrum_m_s, r.n_bonds);
    char line[160];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%d\n", p.arrival_m_s, s.arrival_m_s, r.rho_bulk_kg_m3, seed);
    csv += line;
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%d\n", p.spectrum_m_s, s.spectrum_m_s, r.rho_bulk_kg_m3, seed);
    csv_spectrum += line;
    f.packings.push_back({{"seed", seed}, {"c_l_m_s", p.arrival_m_s}, {"c_s_m_s", s.arrival_m_s},
                          {"spectrum", {{"c_l_m_s", p.spectrum_m_s}, {"c_s_m_s", s.spectrum_m_s}}},
                          {"across_spectrum", {{"c_l_m_s", t.p.speeds.spectrum_m_s}, {"c_s_m_s", t.s.speeds.spectrum_m_s}}},
                          {"shared_estimator", {{"c_l_m_s", r.p.speeds.arrival_m_s}, {"c_s_m_s", r.s.speeds.arrival_m_s}}},
                          {"n_bonds", r.n_bonds}, {"rho_bulk_kg_m3", r.rho_bulk_kg_m3}, {"length_m", r.length_m}});
    mean_length += r.length_m / seeds;
    width = r.width_m;
    duration = r.p.run.time_s.back();
    if (seed == 1) f.seed1 = std::move(r);
  }
  const std::string csv_path = out + "/elastic_waves.csv", csv_spectrum_path = out + "/elastic_waves_spectrum.csv";
  calibrate::write_file_atomic(csv_path, csv);
  calibrate::write_file_atomic(csv_spectrum_path, csv_spectrum);
  const calibrate::ElasticData data = calibrate::read_elastic_csv(csv_path);
  const calibrate::ElasticData data_spectrum = calibrate::read_elastic_csv(csv_spectrum_path);

  // Before issue 6: the arrival readings taken as plane-strain plane-wave speeds (Eqs. 2-3).
  const calibrate::ElasticFit plane = calibrate::fit_elastic(data.rows);
  f.plane_law = calibrate::law_from_fit(plane, calibrate::make_provenance(csv_path, "elastic", data.seeds));
  f.plane_law.diagnostics.push_back("E_Pa, nu: Eqs. 2-3 with the DEM's arrival readings taken as plane-strain "
                                    "plane-wave speeds (biased on a free-sided block: issue 6)");
  f.plane_law_path = out + "/law_wave_plane.json";
  calibrate::write_law(f.plane_law_path, f.plane_law);
  std::fprintf(stderr, "  plane-wave fit (arrival speeds, Eqs. 2-3): E %.4g Pa, nu %.4f\n", plane.E_Pa->value,
               plane.nu->value);

  // Through the continuum: the same block (the seeds' mean height), the same test and reading.
  // The arrival needs the first transit only (kFitRecordTransits); the spectrum the DEM's whole record.
  double c_s_mean = 0;
  for (const auto& r : data.rows) c_s_mean += r.c_s_m_s / double(data.rows.size());
  const calibrate::ContinuumWaveSetup arrival_setup = calibrate::wave_setup(
      data_path("continuum/wave_p.toml"),
      {width, mean_length, kElementSize_m, drive_s, kFitRecordTransits * mean_length / c_s_mean}, calibrate::FrontSign::kDrive,
      calibrate::WaveReading::kArrival);
  const calibrate::ContinuumWaveSetup spectrum_setup =
      calibrate::wave_setup(data_path("continuum/wave_p.toml"), {width, mean_length, kSpectrumFitElement_m, drive_s, duration},
                            calibrate::FrontSign::kDrive, calibrate::WaveReading::kSpectrum);
  f.arrival_law_path = out + "/law_wave_arrival.json";
  f.arrival_fit = fit_through(data.rows, arrival_setup, csv_path, data.seeds, f.arrival_law_path, plane, f.arrival_law);
  f.law_path = out + "/law_wave.json";
  f.fit = fit_through(data_spectrum.rows, spectrum_setup, csv_spectrum_path, data_spectrum.seeds, f.law_path,
                      calibrate::fit_elastic(data_spectrum.rows), f.law);

  // Orthotropic: the spectrum along and across, each on its own block, from the isotropic law.
  const calibrate::ContinuumWaveSetup across_setup = calibrate::wave_setup(
      data_path("continuum/wave_p.toml"), {across_width, across_length, kSpectrumFitElement_m, drive_s, duration},
      calibrate::FrontSign::kDrive, calibrate::WaveReading::kSpectrum);
  f.orthotropic_fit = calibrate::fit_orthotropic_through_continuum(data_spectrum.rows, across, spectrum_setup, across_setup,
                                                                   {f.fit.nu->value, f.fit.E_over_rho_m2_s2->value});
  const calibrate::ContinuumOrthotropicFit& o = f.orthotropic_fit;
  if (!o.C11_Pa || !o.C22_Pa || !o.C12_Pa || !o.C66_Pa)
    throw std::runtime_error("compare: the orthotropic fit through the continuum determined nothing: " +
                             (o.summary.diagnostics.empty() ? std::string("?") : o.summary.diagnostics.back()));
  f.orthotropic_law =
      calibrate::law_from_fit(o, calibrate::make_provenance(csv_spectrum_path, "orthotropic_continuum", data_spectrum.seeds));
  f.orthotropic_law_path = out + "/law_wave_orthotropic.json";
  calibrate::write_law(f.orthotropic_law_path, f.orthotropic_law);
  std::fprintf(stderr,
               "  orthotropic through the continuum (spectrum along and across): C11 %.4g, C22 %.4g, C12 %.4g (tied), "
               "C66 %.4g Pa (%d continuum runs, %.1f s)\n",
               o.C11_Pa->value, o.C22_Pa->value, o.C12_Pa->value, o.C66_Pa->value, o.continuum_runs, o.wall_s);
  return f;
}

// The continuum wave test on the DEM sample's block: width of the box, height from the
// driven base to the top, the same drive and duration, the same reading.
calibrate::ContinuumReading continuum_wave(const continuum::Law& law, const dem::WaveLabResult& d, double drive_s) {
  const calibrate::ContinuumWaveSetup setup =
      calibrate::wave_setup(data_path("continuum/wave_p.toml"),
                            {d.width_m, d.length_m, kElementSize_m, drive_s, d.p.run.time_s.back()}, calibrate::FrontSign::kDrive);
  return calibrate::continuum_reading({*law.nu, *law.E_Pa / law.rho_bulk_kg_m3}, law.rho_bulk_kg_m3, setup);
}

// DEM (solid) against continuum (dashed), one panel per region, top region first.
void overlay(const std::string& path, const std::string& title, const analysis::WaveRecord& d,
             const analysis::WaveRecord& c) {
  std::vector<std::pair<plot::Axes, std::vector<plot::Series>>> panels;
  const std::size_t n = std::min(d.velocity.size(), c.velocity.size());
  for (int g = int(n) - 1; g >= 0; --g) {
    plot::Series sd, sc;
    sd.color = 0;
    sc.color = 1;
    sc.style = plot::Series::Style::Dashed;
    if (g == int(n) - 1) sd.label = "DEM", sc.label = "continuum";
    for (std::size_t k = 0; k < d.velocity[g].size(); ++k) sd.x.push_back(k * d.dt_s * 1e6), sd.y.push_back(d.velocity[g][k]);
    for (std::size_t k = 0; k < c.velocity[g].size(); ++k) sc.x.push_back(k * c.dt_s * 1e6), sc.y.push_back(c.velocity[g][k]);
    plot::Axes ax;
    ax.ylabel = "region " + std::to_string(g + 1) + " (m/s)";
    ax.xlabel = "time (us)";
    panels.push_back({ax, {sd, sc}});
  }
  plot::panels_plot(path, title, panels);
}

json speeds_json(double c_l, double c_s) { return {{"c_l_m_s", c_l}, {"c_s_m_s", c_s}}; }
json speeds_json(const calibrate::WaveSpeeds& c) { return speeds_json(c.c_l_m_s, c.c_s_m_s); }
json errors_json(const calibrate::WaveSpeeds& c, const calibrate::WaveSpeeds& ref) {
  return {{"c_l", rel(c.c_l_m_s, ref.c_l_m_s)}, {"c_s", rel(c.c_s_m_s, ref.c_s_m_s)}};
}

// The continuum's arrival speeds by the shared estimator unchanged (a front of either sign).
json shared_arrival(const calibrate::ContinuumReading& c) {
  return speeds_json(calibrate::read_record(c.p_record, -1.0, calibrate::FrontSign::kEstimator).arrival_m_s,
                     calibrate::read_record(c.s_record, +1.0, calibrate::FrontSign::kEstimator).arrival_m_s);
}

// One wave comparison (P and S) of a DEM sample against the continuum with `law` (spectrum
// through the continuum, read by the spectrum) and, beside it, `arrival_law` (arrival through
// the continuum, read by arrival) and `plane_law` (Eqs. 2-3, read by arrival). Every law is
// judged by the reading it was fitted to; the main law's arrival reading shows the dispersion.
json compare_wave(const continuum::Law& law, const continuum::Law& arrival_law, const continuum::Law& plane_law,
                  const dem::WaveLabResult& d, double drive_s, const std::string& out, const std::string& tag,
                  const std::string& what, bool plots = true) {
  const calibrate::ContinuumReading c = continuum_wave(law, d, drive_s);
  const calibrate::ContinuumReading ca = continuum_wave(arrival_law, d, drive_s);
  const calibrate::ContinuumReading c0 = continuum_wave(plane_law, d, drive_s);
  const analysis::WaveSpeeds dp = calibrate::read_record(d.p.record, -1.0, calibrate::FrontSign::kDrive);
  const analysis::WaveSpeeds ds = calibrate::read_record(d.s.record, +1.0, calibrate::FrontSign::kDrive);
  const calibrate::WaveSpeeds dem_arrival{dp.arrival_m_s, ds.arrival_m_s}, dem_spectrum{dp.spectrum_m_s, ds.spectrum_m_s};
  const calibrate::WaveSpeeds& dem = kLawReading == calibrate::WaveReading::kSpectrum ? dem_spectrum : dem_arrival;
  json j;
  if (plots) {
    overlay(out + "/overlay_" + tag + "p.png", "P wave, " + what + ": DEM (solid) against continuum (dashed)", d.p.record,
            c.p_record);
    overlay(out + "/overlay_" + tag + "s.png", "S wave, " + what + ": DEM (solid) against continuum (dashed)", d.s.record,
            c.s_record);
    j["plots"] = {"overlay_" + tag + "p.png", "overlay_" + tag + "s.png"};
  }
  j["reading"] = calibrate::to_string(kLawReading);
  j["dem"] = speeds_json(dem);
  j["continuum"] = speeds_json(c.speeds(kLawReading));
  j["relative_error"] = errors_json(c.speeds(kLawReading), dem);
  j["dem_arrival"] = speeds_json(dem_arrival);
  j["continuum_arrival"] = speeds_json(c.arrival);
  j["arrival_relative_error"] = errors_json(c.arrival, dem_arrival);
  j["dem_spectrum"] = speeds_json(dem_spectrum);
  j["continuum_spectrum"] = speeds_json(c.spectrum);
  j["continuum_plane_wave"] = speeds_json(c.plane_wave);
  j["arrival_law"] = {{"continuum", speeds_json(ca.arrival)}, {"relative_error", errors_json(ca.arrival, dem_arrival)},
                      {"continuum_spectrum", speeds_json(ca.spectrum)},
                      {"spectrum_relative_error", errors_json(ca.spectrum, dem_spectrum)},
                      {"continuum_plane_wave", speeds_json(ca.plane_wave)}};
  j["plane_wave_law"] = {{"continuum", speeds_json(c0.arrival)}, {"relative_error", errors_json(c0.arrival, dem_arrival)},
                         {"continuum_plane_wave", speeds_json(c0.plane_wave)},
                         {"continuum_shared_estimator", shared_arrival(c0)}};
  j["dem_shared_estimator"] = speeds_json(d.p.speeds.arrival_m_s, d.s.speeds.arrival_m_s);
  j["continuum_shared_estimator"] = shared_arrival(c);
  j["dem_arrival_time_s"] = {{"p", dp.arrival_time_s}, {"s", ds.arrival_time_s}};
  j["continuum_arrival_time_s"] = {{"p", c.p.arrival_time_s}, {"s", c.s.arrival_time_s}};
  j["sample"] = {{"n_particles", d.n_particles}, {"n_bonds", d.n_bonds}, {"width_m", d.width_m},
                 {"length_m", d.length_m}, {"rho_bulk_kg_m3", d.rho_bulk_kg_m3}};
  j["convention"] = "physical speeds; dem/continuum: the law's reading (spectrum: 4 L / T of the fundamental ringing); "
                    "*_arrival: arrival-time regression over the six regions, the front moving with the drive "
                    "(shared_estimator: a front of either sign)";
  std::fprintf(stderr,
               "  %s (%s): c_l DEM %.0f continuum %.0f (%+.1f %%), c_s DEM %.0f continuum %.0f (%+.1f %%); arrival: "
               "c_l %+.1f %%, c_s %+.1f %% (arrival law %+.1f %%, %+.1f %%; plane-wave law %+.1f %%, %+.1f %%)\n",
               what.c_str(), calibrate::to_string(kLawReading), dem.c_l_m_s, c.speeds(kLawReading).c_l_m_s,
               100 * j["relative_error"]["c_l"].get<double>(), dem.c_s_m_s, c.speeds(kLawReading).c_s_m_s,
               100 * j["relative_error"]["c_s"].get<double>(), 100 * j["arrival_relative_error"]["c_l"].get<double>(),
               100 * j["arrival_relative_error"]["c_s"].get<double>(),
               100 * j["arrival_law"]["relative_error"]["c_l"].get<double>(),
               100 * j["arrival_law"]["relative_error"]["c_s"].get<double>(),
               100 * j["plane_wave_law"]["relative_error"]["c_l"].get<double>(),
               100 * j["plane_wave_law"]["relative_error"]["c_s"].get<double>());
  return j;
}

// ---------------------------------------------------------------------------------------
// 2. Quasi-static uniaxial stiffness of the wave sample (the law never saw a static test).

json compare_static(const continuum::Law& law, const continuum::Law& arrival_law, const continuum::Law& plane_law,
                    const continuum::Law& ortho_law, const dem::WaveLabResult& d) {
  const dem::World& w = d.world;
  const std::vector<std::int32_t>& bottom = w.groups.at(w.drives.front().group).members;
  double x0 = HUGE_VAL;
  for (std::size_t k = 0; k < w.p.size(); ++k) x0 = std::min(x0, w.p.x[k] - w.p.r[k]);
  // Top grip: the highest disk of each of as many columns as the bottom grip has disks.
  const std::vector<std::int32_t> top = dem::top_layer(w.p, x0, d.width_m, int(bottom.size()), bottom);
  const dem::UniaxialResult u = dem::uniaxial_stiffness(w, bottom, top, d.width_m);
  if (!u.ok) throw std::runtime_error("compare: the wave sample's network is singular under grip loading");
  // The continuum's grip stiffness of a W x H block between the grips.
  auto grip_run = [](const continuum::Law& l, double W, double H) {
    const int nx = int(std::lround(W / kElementSize_m)), ny = std::max(4, int(std::lround(H / kElementSize_m)));
    return continuum::run_static(l, continuum::read_scene(data_path("continuum/static_uniaxial.toml"),
                                                          {kv("geometry.width_m", W), kv("geometry.height_m", H),
                                                           kv("geometry.nx", nx), kv("geometry.ny", ny)}));
  };
  // The extensometer reading (dem/uniaxial.h): the strain between the quarter-height bands,
  // from the same continuum runs as the grip stiffness.
  auto gauge = [](const dem::UniaxialResult& dem_run, const continuum::StaticRun& c, const continuum::StaticRun& co) {
    const double dem_Pa = dem_run.gauge_stiffness_Pa;
    return json{{"dem_Pa", dem_Pa}, {"continuum_Pa", c.gauge_stiffness_Pa},
                {"relative_error", rel(c.gauge_stiffness_Pa, dem_Pa)}, {"gauge_length_m", dem_run.gauge_length_m},
                {"orthotropic_law", {{"continuum_Pa", co.gauge_stiffness_Pa},
                                     {"relative_error", rel(co.gauge_stiffness_Pa, dem_Pa)}}}};
  };
  auto moduli = [](const continuum::Law& l) {
    const double E = *l.E_Pa, nu = *l.nu;
    return json{{"law_E_Pa", E}, {"law_nu", nu}, {"law_plane_strain_E_prime_Pa", E / (1 - nu * nu)},
                {"law_uniaxial_strain_M_Pa", E * (1 - nu) / ((1 + nu) * (1 - 2 * nu))}};
  };
  const continuum::StaticRun run = grip_run(law, d.width_m, u.grip_height_m);
  const continuum::StaticRun run_o = grip_run(ortho_law, d.width_m, u.grip_height_m);
  const double c = run.stiffness_Pa, co = run_o.stiffness_Pa;
  const double c0 = grip_run(plane_law, d.width_m, u.grip_height_m).stiffness_Pa;
  const double ca = grip_run(arrival_law, d.width_m, u.grip_height_m).stiffness_Pa;
  json j = {{"dem_Pa", u.stiffness_Pa},
            {"continuum_Pa", c},
            {"relative_error", rel(c, u.stiffness_Pa)},
            {"plane_wave_law", {{"continuum_Pa", c0}, {"relative_error", rel(c0, u.stiffness_Pa)}}},
            {"arrival_law", {{"continuum_Pa", ca}, {"relative_error", rel(ca, u.stiffness_Pa)}}},
            {"orthotropic_law", {{"continuum_Pa", co}, {"relative_error", rel(co, u.stiffness_Pa)}}},
            {"grip_height_m", u.grip_height_m},
            {"width_m", u.width_m},
            {"n_bottom", u.n_bottom},
            {"n_top", u.n_top},
            {"method", "DEM: one linear solve of the bonded network (bottom grip fixed, top grip displaced, no "
                       "rotation); continuum: grip loading of the block between the grips' mean heights"}};
  j["gauge"] = gauge(u, run, run_o);
  j.update(moduli(law));
  j["plane_wave_law"].update(moduli(plane_law));
  j["arrival_law"].update(moduli(arrival_law));

  // The same test across the deposition direction: the sample turned by -90 degrees
  // ((x, y) -> (y, -x): the right wall becomes the base), gripped at its side columns. An
  // isotropic law predicts both directions; if the DEM/continuum ratio differs between them,
  // the fabric is anisotropic and no isotropic law can carry both.
  const dem::World r = dem::turned_sample(w);
  const double rw = r.box_width_m;
  const int bins = int(std::lround(rw / (2.0 * r.p.r[0])));
  // Base grip: the turned sample's base (the lowest disk of each column); top grip: the highest.
  const std::vector<std::int32_t>& rbottom = r.groups.at(r.drives.front().group).members;
  const std::vector<std::int32_t> rtop = dem::top_layer(r.p, 0.0, rw, bins, rbottom);
  const dem::UniaxialResult uh = dem::uniaxial_stiffness(r, rbottom, rtop, rw);
  if (uh.ok) {
    const continuum::StaticRun run_h = grip_run(law, rw, uh.grip_height_m);
    const continuum::StaticRun run_ho = grip_run(calibrate::turned(ortho_law), rw, uh.grip_height_m);
    const double ch = run_h.stiffness_Pa, cho = run_ho.stiffness_Pa;
    const double cha = grip_run(arrival_law, rw, uh.grip_height_m).stiffness_Pa;
    j["horizontal"] = {{"dem_Pa", uh.stiffness_Pa}, {"continuum_Pa", ch}, {"relative_error", rel(ch, uh.stiffness_Pa)},
                       {"arrival_law", {{"continuum_Pa", cha}, {"relative_error", rel(cha, uh.stiffness_Pa)}}},
                       {"orthotropic_law", {{"continuum_Pa", cho}, {"relative_error", rel(cho, uh.stiffness_Pa)},
                                            {"horizontal_over_vertical", cho / co}}},
                       {"gauge", gauge(uh, run_h, run_ho)},
                       {"grip_height_m", uh.grip_height_m}, {"width_m", rw}, {"n_bottom", uh.n_bottom}, {"n_top", uh.n_top},
                       {"dem_horizontal_over_vertical", uh.stiffness_Pa / u.stiffness_Pa}};
    const json& g = j["horizontal"]["gauge"];
    const json& gv = j["gauge"];
    std::fprintf(stderr,
                 "  gauge (quarter-height bands): along DEM %.4g Pa, continuum %+.1f %%, orthotropic %+.1f %%; across DEM "
                 "%.4g Pa, continuum %+.1f %%, orthotropic %+.1f %%\n",
                 gv["dem_Pa"].get<double>(), 100 * gv["relative_error"].get<double>(),
                 100 * gv["orthotropic_law"]["relative_error"].get<double>(), g["dem_Pa"].get<double>(),
                 100 * g["relative_error"].get<double>(), 100 * g["orthotropic_law"]["relative_error"].get<double>());
    std::fprintf(stderr,
                 "  across the deposition direction: DEM %.4g Pa, continuum %.4g Pa (%+.1f %%; orthotropic law %.4g Pa, "
                 "%+.1f %%); %zu + %zu grip disks\n",
                 uh.stiffness_Pa, ch, 100 * rel(ch, uh.stiffness_Pa), cho, 100 * rel(cho, uh.stiffness_Pa), uh.n_bottom,
                 uh.n_top);
  } else {
    std::fprintf(stderr, "  across the deposition direction: the turned network is singular under its side grips; skipped\n");
  }
  std::fprintf(stderr,
               "  stiffness: DEM %.4g Pa, continuum %.4g Pa (%+.1f %%; orthotropic law %.4g Pa, %+.1f %%; arrival law %.4g Pa, "
               "%+.1f %%; plane-wave law %.4g Pa, %+.1f %%); H = %.2f mm, %zu + %zu grip disks\n",
               u.stiffness_Pa, c, 100 * rel(c, u.stiffness_Pa), co, 100 * rel(co, u.stiffness_Pa), ca,
               100 * rel(ca, u.stiffness_Pa), c0,
               100 * rel(c0, u.stiffness_Pa), u.grip_height_m * 1e3,
               u.n_bottom, u.n_top);
  return j;
}

// ---------------------------------------------------------------------------------------
// 3. The square array: orthotropic constants, then K_Ic, a0 on the large sample.

struct LatticeLaw {
  calibrate::PlaneStiffness C;
  double rho_bulk = 0;
  json checks;
};

LatticeLaw lattice_law() {
  const dem::GriffithSpec spec = dem::paper_spec();
  dem::World w = dem::build_tensile_sample(spec);
  // The vertical bond of the lowest column; all bonds of the intact array are alike.
  const std::size_t k = dem::find_bond(w, 0, spec.columns);
  calibrate::SquareLattice lat{dem::spacing_m(spec), spec.radius_m, w.bonds.kn[k], w.bonds.ks[k], w.bonds.kr[k]};
  LatticeLaw L;
  L.C = calibrate::square_lattice_long_wave(lat);
  L.rho_bulk = calibrate::square_lattice_density(lat, spec.density_kg_m3);

  // Cross-check 1: the DEM's quasi-static stiffness of the uncracked 8 x 59 array (C22).
  const dem::UniaxialResult u = dem::uniaxial_stiffness(w, w.groups.at(w.group_index("bottom")).members,
                                                        w.groups.at(w.group_index("top")).members, dem::width_m(spec));
  // Cross-check 2: DEM lattice wave tests (data/scenes/lattice_wave.toml: the same disks and
  // bonds, 30 x 300) along y; by the lattice's 90-degree symmetry c_lx = c_ly.
  const dem::WaveLabResult lw = dem::run_wave_lab(dem::load_scene(data_path("scenes/lattice_wave.toml")));
  calibrate::LatticeMeasurement m{lw.p.speeds.arrival_m_s, lw.p.speeds.arrival_m_s, lw.s.speeds.arrival_m_s, L.rho_bulk,
                                 std::nullopt, std::nullopt};
  const calibrate::LatticeFit lf = calibrate::fit_lattice({m});
  L.checks = {{"analytic", {{"C11_Pa", L.C.C11_Pa}, {"C22_Pa", L.C.C22_Pa}, {"C12_Pa", L.C.C12_Pa}, {"C66_Pa", L.C.C66_Pa},
                            {"rho_bulk_kg_m3", L.rho_bulk},
                            {"c_l_m_s", std::sqrt(L.C.C22_Pa / L.rho_bulk)}, {"c_s_m_s", std::sqrt(L.C.C66_Pa / L.rho_bulk)}}},
              {"dem_static_C22_Pa", u.stiffness_Pa},
              {"dem_static_C22_relative", rel(u.stiffness_Pa, L.C.C22_Pa)},
              {"dem_wave", {{"c_l_m_s", lw.p.speeds.arrival_m_s}, {"c_s_m_s", lw.s.speeds.arrival_m_s},
                            {"C22_Pa", lf.C22_Pa ? lf.C22_Pa->value : NAN}, {"C66_Pa", lf.C66_Pa ? lf.C66_Pa->value : NAN}}},
              {"dem_wave_C22_relative", lf.C22_Pa ? rel(lf.C22_Pa->value, L.C.C22_Pa) : NAN},
              {"dem_wave_C66_relative", lf.C66_Pa ? rel(lf.C66_Pa->value, L.C.C66_Pa) : NAN},
              {"used", "analytic long-wave values (exact homogenisation of the bonds; C12 = 0: the lattice has no "
                       "Poisson coupling between its axes)"}};
  std::fprintf(stderr,
               "  square array: C22 = C11 = k_n = %.4g Pa, C66 = %.4g Pa, C12 = 0; DEM static C22 %.4g (%+.2f %%), "
               "DEM waves C22 %.4g (%+.1f %%), C66 %.4g (%+.1f %%)\n",
               L.C.C22_Pa, L.C.C66_Pa, u.stiffness_Pa, 100 * rel(u.stiffness_Pa, L.C.C22_Pa),
               L.checks["dem_wave"]["C22_Pa"].get<double>(), 100 * L.checks["dem_wave_C22_relative"].get<double>(),
               L.checks["dem_wave"]["C66_Pa"].get<double>(), 100 * L.checks["dem_wave_C66_relative"].get<double>());
  return L;
}

struct Strength {
  int n = 0;
  double a_m = 0, dem_Pa = 0;
};

std::vector<Strength> dem_flat_sweep(const dem::GriffithSpec& spec, const std::vector<int>& cracks, const char* name) {
  std::vector<Strength> out;
  for (int n : cracks) {
    const dem::StrengthResult r = dem::static_strength(spec, dem::CrackSet::Flat, n, dem::CrackLaw{});
    out.push_back({n, dem::half_length_m(spec, n), r.strength_Pa});
    std::fprintf(stderr, "  DEM %s flat N = %2d: %.4g Pa\n", name, n, r.strength_Pa);
  }
  return out;
}

std::vector<Strength> large_sweep(const CompareOptions& opt, const dem::GriffithSpec& spec) {
  const std::string csv_path = opt.out + "/griffith_large_flat.csv";
  if (opt.reuse_large && fs::exists(csv_path)) {
    std::fprintf(stderr, "  reusing %s\n", csv_path.c_str());
    std::vector<Strength> out;
    const calibrate::GriffithData d = calibrate::read_griffith_csv(csv_path);
    for (const auto& r : d.rows) out.push_back({int(std::lround(2 * r.half_length_m / dem::spacing_m(spec))), r.half_length_m, r.strength_Pa});
    return out;
  }
  const std::vector<Strength> out = dem_flat_sweep(spec, opt.large_cracks, "large");
  std::string csv = "# DEM flat-crack strengths, large Griffith sample (" + std::to_string(spec.rows) + " x " +
                    std::to_string(spec.columns) + "), static path\nhalf_length_m,strength_Pa,width_m\n";
  for (const auto& s : out) {
    char line[128];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g\n", s.a_m, s.dem_Pa, dem::width_m(spec));
    csv += line;
  }
  calibrate::write_file_atomic(csv_path, csv);
  return out;
}

// The continuum strength of a centre crack of half-length a_eff in the DEM geometry: width
// columns * s, grip separation (rows - 1) s, crack at mid-height (the DEM's middle plane).
// The continuum twin of a Griffith array: the array's outline between the grips' centres,
// per_spacing elements per lattice spacing, a centre crack of half-length a, plus `more`.
continuum::StaticRun continuum_tension(const continuum::Law& law, const dem::GriffithSpec& spec, double a,
                                       int per_spacing, std::vector<std::string> more) {
  const double s = dem::spacing_m(spec);
  std::vector<std::string> ov = {kv("geometry.width_m", dem::width_m(spec)), kv("geometry.height_m", (spec.rows - 1) * s),
                                 kv("geometry.nx", spec.columns * per_spacing),
                                 kv("geometry.ny", (spec.rows - 1) * per_spacing), kv("crack.half_length_m", a)};
  ov.insert(ov.end(), more.begin(), more.end());
  return continuum::run_static(law, continuum::read_scene(data_path("continuum/griffith_paper.toml"), ov));
}

double continuum_strength(const continuum::Law& law, const dem::GriffithSpec& spec, double a_eff, int per_spacing,
                          int j_inner, int j_outer) {
  const continuum::StaticRun r = continuum_tension(
      law, spec, a_eff, per_spacing,
      {kv("crack.j_inner_elements", double(j_inner)), kv("crack.j_outer_elements", double(j_outer))});
  return r.strength_Pa ? *r.strength_Pa : NAN;
}

// The continuum meshes the crack between nodes, so a tip between two nodes would be snapped
// (by up to half an element: 4 % on a at N = 4 on the large sample's 2 elements per
// spacing). Instead solve at the two bracketing node lengths and interpolate K_I linearly in
// a (K_I / sigma = K_Ic / sigma_c, smooth in a): 1/sigma_c(a) = (1 - t)/sigma_c(a_lo) + t/sigma_c(a_hi).
double continuum_strength_at(const continuum::Law& law, const dem::GriffithSpec& spec, double a, int per_spacing,
                             int j_inner, int j_outer) {
  const double h = dem::spacing_m(spec) / per_spacing;
  const double k = std::floor(a / h + 1e-9), t = a / h - k;
  if (t < 1e-6) return continuum_strength(law, spec, k * h, per_spacing, j_inner, j_outer);
  const double lo = continuum_strength(law, spec, k * h, per_spacing, j_inner, j_outer);
  const double hi = continuum_strength(law, spec, (k + 1) * h, per_spacing, j_inner, j_outer);
  return 1.0 / ((1.0 - t) / lo + t / hi);
}

// The point-stress (tip-bond) prediction: the continuum's opening stress a distance r ahead
// of the tip of the crack as cut (half-length a), per unit applied stress, against the
// critical stress C fitted with r on the large sample (calibrate point_stress):
// sigma_c = C / (sigma_yy(a + r) / sigma). `per_spacing` must put r 10 or more elements
// from the tip (continuum/fracture.h).
double continuum_point_strength(const continuum::Law& law, const dem::GriffithSpec& spec, double a, double r,
                                double C, int per_spacing) {
  const continuum::StaticRun run = continuum_tension(law, spec, a, per_spacing, {kv("crack.point_stress_m", r)});
  return run.point_stress_Pa ? C * run.applied_stress_Pa / *run.point_stress_Pa : NAN;
}

// `with_pure`: also the continuum without a0 (the crack as cut); `n_min`: skip shorter cracks.
json griffith_rows(const continuum::Law& law, const dem::GriffithSpec& spec, const std::vector<Strength>& dem_pts,
                   const char* geometry, int per_spacing, int j_inner, int j_outer, bool with_pure, int n_min) {
  json rows = json::array();
  const double a0 = law.a0_m.value_or(0.0);
  for (const auto& p : dem_pts) {
    if (p.n < n_min) continue;
    const double c = continuum_strength_at(law, spec, p.a_m + a0, per_spacing, j_inner, j_outer);
    const double fed = calibrate::griffith_strength(*law.K_Ic_Pa_sqrt_m, a0, p.a_m, dem::width_m(spec));
    json row = {{"geometry", geometry}, {"set", "flat"}, {"n_bonds", p.n}, {"half_length_m", p.a_m},
                {"dem_Pa", p.dem_Pa}, {"continuum_Pa", c}, {"feddersen_Pa", fed}, {"relative_error", rel(c, p.dem_Pa)}};
    if (with_pure) row["continuum_no_a0_Pa"] = a0 > 0 ? continuum_strength_at(law, spec, p.a_m, per_spacing, j_inner, j_outer) : c;
    rows.push_back(row);
    std::fprintf(stderr, "  %s N = %2d: DEM %.4g Pa, continuum %.4g Pa (%+.1f %%)\n", geometry, p.n, p.dem_Pa, c,
                 100 * rel(c, p.dem_Pa));
  }
  return rows;
}

void strength_plot(const std::string& path, const std::string& title, const json& rows) {
  plot::Series d, c, c0, f, ps;
  d.label = "DEM (flat)", d.style = plot::Series::Style::Markers, d.color = 0;
  c.label = "continuum, a + a0", c.style = plot::Series::Style::LineMarkers, c.color = 1;
  c0.label = "continuum, a (no a0)", c0.style = plot::Series::Style::Dashed, c0.color = 2;
  f.label = "Feddersen formula, a + a0", f.style = plot::Series::Style::Dashed, f.color = 7;
  ps.label = "continuum, point stress at r", ps.style = plot::Series::Style::Markers, ps.color = 3;
  for (const auto& r : rows) {
    const double a = r["half_length_m"].get<double>() * 1e3;
    d.x.push_back(a), d.y.push_back(r["dem_Pa"].get<double>() / 1e6);
    c.x.push_back(a), c.y.push_back(r["continuum_Pa"].get<double>() / 1e6);
    if (r.contains("continuum_no_a0_Pa")) c0.x.push_back(a), c0.y.push_back(r["continuum_no_a0_Pa"].get<double>() / 1e6);
    f.x.push_back(a), f.y.push_back(r["feddersen_Pa"].get<double>() / 1e6);
    if (r.contains("continuum_point_stress_Pa"))
      ps.x.push_back(a), ps.y.push_back(r["continuum_point_stress_Pa"].get<double>() / 1e6);
  }
  plot::Axes ax;
  ax.title = title;
  ax.xlabel = "crack half-length a (mm)";
  ax.ylabel = "strength (MPa)";
  ax.logx = ax.logy = true;
  std::vector<plot::Series> series = {d, c, f};
  if (!c0.x.empty()) series.push_back(c0);
  if (!ps.x.empty()) series.push_back(ps);
  plot::line_plot(path, ax, series);
}

double max_abs_error(const json& rows, int n_min) {
  double e = 0;
  for (const auto& r : rows)
    if (r["n_bonds"].get<int>() >= n_min) e = std::max(e, std::abs(r["relative_error"].get<double>()));
  return e;
}

// The mean over samples of each reading (DEM and continuum, each on its own sample) and the
// relative errors of the means, for the keys compare_wave writes.
json mean_wave(const json& runs) {
  auto mean = [&runs](const std::vector<std::string>& path) {
    double c_l = 0, c_s = 0;
    for (const auto& r : runs) {
      const json* v = &r;
      for (const auto& k : path) v = &(*v)[k];
      c_l += (*v)["c_l_m_s"].get<double>() / double(runs.size());
      c_s += (*v)["c_s_m_s"].get<double>() / double(runs.size());
    }
    return calibrate::WaveSpeeds{c_l, c_s};
  };
  json j;
  j["samples"] = runs.size();
  j["reading"] = runs.at(0)["reading"];
  j["dem"] = speeds_json(mean({"dem"}));
  j["continuum"] = speeds_json(mean({"continuum"}));
  j["relative_error"] = errors_json(mean({"continuum"}), mean({"dem"}));
  j["dem_arrival"] = speeds_json(mean({"dem_arrival"}));
  j["continuum_arrival"] = speeds_json(mean({"continuum_arrival"}));
  j["arrival_relative_error"] = errors_json(mean({"continuum_arrival"}), mean({"dem_arrival"}));
  j["arrival_law"] = {{"continuum", speeds_json(mean({"arrival_law", "continuum"}))},
                      {"relative_error", errors_json(mean({"arrival_law", "continuum"}), mean({"dem_arrival"}))}};
  j["plane_wave_law"] = {{"continuum", speeds_json(mean({"plane_wave_law", "continuum"}))},
                         {"relative_error", errors_json(mean({"plane_wave_law", "continuum"}), mean({"dem_arrival"}))}};
  return j;
}

}  // namespace

json run_compare(const CompareOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(opt.out);
  const std::string scene = data_path("scenes/paper_wave.toml");
  const double drive_s = dem::load_scene(scene).drives.at(0).until_s;
  json j;

  std::fprintf(stderr, "[compare 1/6] E, nu from the paper's wave sample, %d packings, through the continuum\n", opt.seeds);
  WaveFit wf = fit_wave_law(scene, opt.out, opt.seeds, drive_s);
  const continuum::Law wave_law = continuum::read_law(wf.law_path);
  const continuum::Law plane_law = continuum::read_law(wf.plane_law_path);
  const continuum::Law arrival_law = continuum::read_law(wf.arrival_law_path);
  const continuum::Law ortho_law = continuum::read_law(wf.orthotropic_law_path);
  j["laws"]["wave"] = calibrate::law_to_json(wf.law);
  j["laws"]["wave"]["file"] = "law_wave.json";
  j["laws"]["wave_plane"] = calibrate::law_to_json(wf.plane_law);
  j["laws"]["wave_plane"]["file"] = "law_wave_plane.json";
  j["packings"] = wf.packings;
  j["laws"]["wave_arrival"] = calibrate::law_to_json(wf.arrival_law);
  j["laws"]["wave_arrival"]["file"] = "law_wave_arrival.json";
  j["laws"]["wave_orthotropic"] = calibrate::law_to_json(wf.orthotropic_law);
  j["laws"]["wave_orthotropic"]["file"] = "law_wave_orthotropic.json";
  j["wave_fit_orthotropic"] = calibrate::fit_to_json(wf.orthotropic_fit);
  // The fits' own checks (fitted, not predictions): the continuum on the seeds' mean block
  // against the DEM's mean readings.
  auto fit_check = [](const calibrate::ContinuumElasticFit& f) {
    return json{{"reading", f.reading},
                {"dem", speeds_json(f.c_l_m_s.value, f.c_s_m_s.value)},
                {"dem_sigma_of_mean", speeds_json(f.c_l_m_s.sigma.value_or(NAN), f.c_s_m_s.sigma.value_or(NAN))},
                {"continuum", speeds_json(f.continuum_at_fit)},
                {"continuum_start_law", speeds_json(f.continuum_at_start)},
                {"law_plane_wave_speeds", speeds_json(f.plane_wave_at_fit)},
                {"relative_error", {{"c_l", rel(f.continuum_at_fit.c_l_m_s, f.c_l_m_s.value)},
                                    {"c_s", rel(f.continuum_at_fit.c_s_m_s, f.c_s_m_s.value)}}},
                {"continuum_runs", f.continuum_runs},
                {"wall_s", f.wall_s}};
  };
  j["wave_fit"] = fit_check(wf.fit);
  j["wave_fit_arrival"] = fit_check(wf.arrival_fit);

  std::fprintf(stderr, "[compare 2/6] the same wave test on the continuum, region by region (fitted)\n");
  j["wave"] = compare_wave(wave_law, arrival_law, plane_law, wf.seed1, drive_s, opt.out, "", "same sample (seed 1)");

  std::fprintf(stderr, "[compare 3/6] unseen: twice-as-tall samples (540 disks, same box), %d packings\n", opt.seeds);
  // Seed 1 region by region (overlays), and the mean over the same seeds as the fit: one
  // packing scatters by the seed spread (3.5 % on c_l, 6 % on c_s), the law is a mean.
  json tall_runs = json::array();
  for (int seed = 1; seed <= opt.seeds; ++seed) {
    const dem::WaveLabResult tall = dem::run_wave_lab(
        dem::load_scene(scene, {"sample.deposit.count=540", "sample.deposit.seed=" + std::to_string(seed)}));
    json t = compare_wave(wave_law, arrival_law, plane_law, tall, drive_s, opt.out, "tall_",
                          "twice as tall, seed " + std::to_string(seed), seed == 1);
    t["seed"] = seed;
    if (seed == 1) j["wave_tall"] = t;
    tall_runs.push_back(std::move(t));
  }
  j["wave_tall_mean"] = mean_wave(tall_runs);

  std::fprintf(stderr, "[compare 4/6] unseen: quasi-static uniaxial stiffness of the wave sample\n");
  j["static_stiffness"] = compare_static(wave_law, arrival_law, plane_law, ortho_law, wf.seed1);

  double point_max = NAN, paper_max = NAN;
  if (opt.griffith) {
    std::fprintf(stderr, "[compare 5/6] the square array: orthotropic law; K_Ic, a0 from the large sample only\n");
    const LatticeLaw L = lattice_law();
    j["lattice_checks"] = L.checks;
    const dem::GriffithSpec large = dem::large_spec(2), paper = dem::paper_spec();
    const std::vector<Strength> large_pts = large_sweep(opt, large);
    std::vector<calibrate::CrackStrength> rows;
    for (const auto& p : large_pts) rows.push_back({p.a_m, p.dem_Pa, dem::width_m(large)});
    const calibrate::GriffithFit gf = calibrate::fit_griffith(rows);
    calibrate::Law lattice;
    lattice.C11_Pa = calibrate::Estimate{L.C.C11_Pa, {}};
    lattice.C22_Pa = calibrate::Estimate{L.C.C22_Pa, {}};
    lattice.C12_Pa = calibrate::Estimate{L.C.C12_Pa, {}};
    lattice.C66_Pa = calibrate::Estimate{L.C.C66_Pa, {}};
    lattice.rho_bulk_kg_m3 = calibrate::Estimate{L.rho_bulk, {}};
    lattice.diagnostics.push_back("C_Pa: long-wave homogenisation of the square array's bonds "
                                  "(calibrate::square_lattice_long_wave), cross-checked against DEM tests");
    lattice.provenance.granlab_version = wf.law.provenance.granlab_version;
    lattice.provenance.date_utc = wf.law.provenance.date_utc;
    const calibrate::Law griffith_law =
        calibrate::law_from_fit(gf, calibrate::make_provenance(opt.out + "/griffith_large_flat.csv", "griffith", {}));
    const calibrate::Law lat_law = calibrate::merge_laws({lattice, griffith_law}, {"lattice", "griffith"});
    calibrate::write_law(opt.out + "/law_lattice.json", lat_law);
    const continuum::Law lattice_claw = continuum::read_law(opt.out + "/law_lattice.json");
    j["laws"]["lattice"] = calibrate::law_to_json(lat_law);
    j["laws"]["lattice"]["file"] = "law_lattice.json";
    std::fprintf(stderr, "  fit (large sample, flat, Feddersen): K_Ic = %.4g Pa sqrt(m), a0 = %.3g mm\n",
                 lattice_claw.K_Ic_Pa_sqrt_m.value_or(NAN), 1e3 * lattice_claw.a0_m.value_or(NAN));

    std::fprintf(stderr, "[compare 6/6] unseen: strength of the paper's 8 x 59 array against crack length\n");
    std::vector<int> paper_cracks;
    for (int n = 1; n <= opt.paper_max_crack; ++n) paper_cracks.push_back(n);
    const std::vector<Strength> paper_pts = dem_flat_sweep(paper, paper_cracks, "8 x 59");
    // 8 elements per spacing on the 8 x 59 array (the crack tip snapped to s/8), 2 on the large.
    json paper_rows = griffith_rows(lattice_claw, paper, paper_pts, "paper", 8, 2, 12, true, 1);
    // The same array by the point-stress law fitted on the large sample (C, r), at 32 elements
    // per spacing (r about 12 elements from the tip), for a few crack lengths: the test of
    // whether the grips, 3.5 spacings from the crack, break the K-dominance the Griffith law needs.
    point_max = 0.0;
    if (gf.point_stress.C_Pa && gf.point_stress.r_m) {
      const double C = gf.point_stress.C_Pa->value, r = gf.point_stress.r_m->value;
      std::fprintf(stderr, "  point-stress law (large sample): C = %.4g Pa, r = %.3g mm (%.2f spacings), rms %.2f %%\n", C,
                   1e3 * r, r / dem::spacing_m(paper), 100 * gf.point_stress.rms_log_residual.value_or(NAN));
      for (auto& row : paper_rows) {
        const int n = row["n_bonds"].get<int>();
        if (n != 6 && n != 13 && n != 25) continue;
        const double c = continuum_point_strength(lattice_claw, paper, row["half_length_m"].get<double>(), r, C, 32);
        row["continuum_point_stress_Pa"] = c;
        row["point_stress_relative_error"] = rel(c, row["dem_Pa"].get<double>());
        point_max = std::max(point_max, std::abs(rel(c, row["dem_Pa"].get<double>())));
        std::fprintf(stderr, "  paper N = %2d: DEM %.4g Pa, continuum point stress %.4g Pa (%+.1f %%)\n", n,
                     row["dem_Pa"].get<double>(), c, 100 * rel(c, row["dem_Pa"].get<double>()));
      }
      j["point_stress_law"] = {{"C_Pa", C}, {"r_m", r}, {"r_spacings", r / dem::spacing_m(paper)},
                               {"rms_log_residual", gf.point_stress.rms_log_residual.value_or(NAN)},
                               {"fitted_on", "large sample, flat cracks"},
                               {"law", "sigma_c = C sqrt(2 a r + r^2) / (a + r) in a wide plate; in the strip, "
                                       "C / (continuum sigma_yy(a + r) per unit applied stress)"}};
    }
    j["griffith"] = paper_rows;
    paper_max = max_abs_error(paper_rows, 6);
    strength_plot(opt.out + "/strength_paper.png", "8 x 59 array, flat cracks: DEM against continuum", paper_rows);
    if (opt.large_continuum) {
      const json large_rows = griffith_rows(lattice_claw, large, large_pts, "large", 2, 1, 5, false, 4);
      for (const auto& r : large_rows) j["griffith"].push_back(r);
      strength_plot(opt.out + "/strength_large.png", "150 x 301 array, flat cracks (the fit's data): DEM against continuum",
                    large_rows);
    }
  }

  j["agreement"] = {
      {"wave_c_l", j["wave"]["relative_error"]["c_l"]},
      {"wave_c_s", j["wave"]["relative_error"]["c_s"]},
      {"wave_tall_c_l", j["wave_tall_mean"]["relative_error"]["c_l"]},
      {"wave_tall_c_s", j["wave_tall_mean"]["relative_error"]["c_s"]},
      {"wave_tall_seed1_c_l", j["wave_tall"]["relative_error"]["c_l"]},
      {"wave_tall_seed1_c_s", j["wave_tall"]["relative_error"]["c_s"]},
      {"wave_arrival_c_l", j["wave"]["arrival_relative_error"]["c_l"]},
      {"wave_arrival_c_s", j["wave"]["arrival_relative_error"]["c_s"]},
      {"wave_tall_arrival_c_l", j["wave_tall_mean"]["arrival_relative_error"]["c_l"]},
      {"wave_tall_arrival_c_s", j["wave_tall_mean"]["arrival_relative_error"]["c_s"]},
      {"static_stiffness", j["static_stiffness"]["relative_error"]},
      {"static_stiffness_orthotropic_law", j["static_stiffness"]["orthotropic_law"]["relative_error"]},
      {"static_gauge", j["static_stiffness"]["gauge"]["relative_error"]},
      {"static_stiffness_across", j["static_stiffness"].contains("horizontal") ? j["static_stiffness"]["horizontal"]["relative_error"] : json(nullptr)},
      {"static_stiffness_across_orthotropic_law",
       j["static_stiffness"].contains("horizontal") ? j["static_stiffness"]["horizontal"]["orthotropic_law"]["relative_error"]
                                                    : json(nullptr)},
      {"reading", calibrate::to_string(kLawReading)},
      {"paper_flat_N_ge_6_max_abs", std::isfinite(paper_max) ? json(paper_max) : json(nullptr)},
      {"paper_flat_point_stress_max_abs", std::isfinite(point_max) ? json(point_max) : json(nullptr)},
      {"targets", {{"wave", 0.03}, {"static_stiffness", 0.05}, {"paper_flat_N_ge_6", 0.10}}}};
  for (const char* law : {"plane_wave_law", "arrival_law"})
    j[std::string("agreement_") + law] = {
        {"reading", "arrival"},
        {"wave_c_l", j["wave"][law]["relative_error"]["c_l"]},
        {"wave_c_s", j["wave"][law]["relative_error"]["c_s"]},
        {"wave_tall_c_l", j["wave_tall_mean"][law]["relative_error"]["c_l"]},
        {"wave_tall_c_s", j["wave_tall_mean"][law]["relative_error"]["c_s"]},
        {"static_stiffness", j["static_stiffness"][law]["relative_error"]}};
  j["wall_s"] = seconds_since(t0);
  calibrate::write_file_atomic(opt.out + "/compare.json", j.dump(2) + "\n");
  calibrate::write_file_atomic(opt.out + "/report.md", compare_report(j));
  std::fprintf(stderr, "compare done in %.1f s; outputs in %s\n", j["wall_s"].get<double>(), opt.out.c_str());
  return j;
}

std::string compare_report(const json& j) {
  auto pct = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%+.1f %%", 100 * x);
    return std::string(b);
  };
  auto num = [](double x, const char* f = "%.0f") {
    char b[48];
    std::snprintf(b, sizeof b, f, x);
    return std::string(b);
  };
  std::string r = "# DEM against continuum (granlab compare)\n\n";
  const json& lw = j["laws"]["wave"];
  const json& la = j["laws"]["wave_arrival"];
  const json& lp = j["laws"]["wave_plane"];
  auto law_text = [&num](const json& l) {
    return "E = " + num(l.value("E_Pa", NAN), "%.4g") + " Pa, nu = " + num(l.value("nu", NAN), "%.4f");
  };
  r += "Wave-sample laws, from " + std::to_string(j["packings"].size()) +
       " packings. Each E, nu is fitted *through the continuum*: the continuum, on the DEM sample's block, in the same "
       "wave test and read by the same estimator, gives the DEM's mean speeds.\n\n"
       "- `law_wave.json` (" + law_text(lw) + "), the law every check uses: read by the spectrum, c = 4 L / T of the "
       "block's fundamental ringing. That is the long-wave limit, which is what a dispersion-free continuum and a static "
       "test carry.\n"
       "- `law_wave_arrival.json` (" + law_text(la) + "): read by the arrival regression of the first front (moving with "
       "the drive). The 2 us pulse is about two spacings long, so on the dispersive packing this reading lags.\n"
       "- `law_wave_plane.json` (" + law_text(lp) + "): the arrival speeds taken as plane-wave speeds (Eqs. 2-3, as before "
       "issue 6).\n";
  if (j.contains("lattice_checks") && j["laws"].contains("lattice"))
    r += "- `law_lattice.json` (square array: C11 = C22 = " +
         num(j["lattice_checks"]["analytic"]["C22_Pa"].get<double>(), "%.4g") + " Pa, C66 = " +
         num(j["lattice_checks"]["analytic"]["C66_Pa"].get<double>(), "%.4g") + " Pa, C12 = 0; K_Ic = " +
         num(j["laws"]["lattice"].value("K_Ic_Pa_sqrt_m", NAN), "%.4g") + " Pa sqrt(m), a0 = " +
         num(1e3 * j["laws"]["lattice"].value("a0_m", NAN), "%.3g") + " mm from the large sample only).\n";
  r += "\n## Wave tests\n\nErrors of the continuum against the DEM. The main law is read by the spectrum, and also "
       "by arrival; the two other laws are read by arrival, the reading they were fitted to.\n\n"
       "| test | what | DEM c_l | continuum c_l | err | arrival err | arrival law | plane-wave law | DEM c_s | continuum "
       "c_s | err | arrival err | arrival law | plane-wave law |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const json& wf = j["wave_fit"];
  const json& wfa = j["wave_fit_arrival"];
  auto fit_err = [](const json& f, const char* c) {
    return f["continuum"][c].get<double>() / f["dem"][c].get<double>() - 1;
  };
  r += "| seeds' mean, their mean block | fitted | " + num(wf["dem"]["c_l_m_s"]) + " | " + num(wf["continuum"]["c_l_m_s"]) +
       " | " + pct(fit_err(wf, "c_l_m_s")) + " | | " + pct(fit_err(wfa, "c_l_m_s")) + " | | " + num(wf["dem"]["c_s_m_s"]) +
       " | " + num(wf["continuum"]["c_s_m_s"]) + " | " + pct(fit_err(wf, "c_s_m_s")) + " | | " + pct(fit_err(wfa, "c_s_m_s")) +
       " | |\n";
  const std::vector<std::pair<const char*, const char*>> rows = {
      {"wave", "seed 1, its own block | fitted (one of the seeds)"},
      {"wave_tall", "twice as tall (540 disks), seed 1 | predicted"},
      {"wave_tall_mean", "twice as tall, mean of the seeds | predicted"}};
  for (const auto& [k, label] : rows) {
    const json& w = j[k];
    auto cols = [&](const char* c) {
      return num(w["dem"][std::string(c) + "_m_s"]) + " | " + num(w["continuum"][std::string(c) + "_m_s"]) + " | " +
             pct(w["relative_error"][c]) + " | " + pct(w["arrival_relative_error"][c]) + " | " +
             pct(w["arrival_law"]["relative_error"][c]) + " | " + pct(w["plane_wave_law"]["relative_error"][c]);
    };
    r += std::string("| ") + label + " | " + cols("c_l") + " | " + cols("c_s") + " |\n";
  }
  double sd_l = 0, sd_s = 0, m_l = 0, m_s = 0;
  const std::size_t np = j["packings"].size();
  for (const auto& p : j["packings"])
    m_l += p["spectrum"]["c_l_m_s"].get<double>() / np, m_s += p["spectrum"]["c_s_m_s"].get<double>() / np;
  for (const auto& p : j["packings"])
    sd_l += std::pow(p["spectrum"]["c_l_m_s"].get<double>() - m_l, 2),
        sd_s += std::pow(p["spectrum"]["c_s_m_s"].get<double>() - m_s, 2);
  if (np > 1) sd_l = std::sqrt(sd_l / (np - 1)) / m_l, sd_s = std::sqrt(sd_s / (np - 1)) / m_s;
  r += "\nThe seed-to-seed spread of the DEM's spectrum readings (sample standard deviation, " + std::to_string(np) +
       " packings) is " + num(100 * sd_l, "%.1f") + " % on c_l and " + num(100 * sd_s, "%.1f") +
       " % on c_s, so a single sample differs from the law's mean by about that much. The main law's own plane-wave "
       "speeds are c_l = " + num(wf["law_plane_wave_speeds"]["c_l_m_s"]) + " and c_s = " +
       num(wf["law_plane_wave_speeds"]["c_s_m_s"]) + " m/s. Read by arrival, the main law runs ahead of the DEM: the "
       "DEM's short-wavelength front lags its long-wave speed (the packing is dispersive), and a continuum has no "
       "dispersion.\n";
  r += "\nRegion histories: `overlay_p.png`, `overlay_s.png` (same sample), `overlay_tall_p.png`, `overlay_tall_s.png` "
       "(tall, seed 1).\n\n";
  const json& st = j["static_stiffness"];
  r += "## Quasi-static uniaxial stiffness of the wave sample (predicted)\n\nDEM " + num(st["dem_Pa"], "%.4g") +
       " Pa. Continuum " + num(st["continuum_Pa"], "%.4g") + " Pa (" + pct(st["relative_error"]) + ") with the main law, " +
       num(st["arrival_law"]["continuum_Pa"], "%.4g") + " Pa (" + pct(st["arrival_law"]["relative_error"]) +
       ") with the arrival law, " + num(st["plane_wave_law"]["continuum_Pa"], "%.4g") + " Pa (" +
       pct(st["plane_wave_law"]["relative_error"]) + ") with the plane-wave law. The grips are " +
       num(1e3 * st["grip_height_m"].get<double>(), "%.2f") + " mm apart. For reference, the main law has E = " +
       num(st["law_E_Pa"], "%.4g") + ", E/(1-nu^2) = " + num(st["law_plane_strain_E_prime_Pa"], "%.4g") +
       " and a uniaxial-strain modulus of " + num(st["law_uniaxial_strain_M_Pa"], "%.4g") + " Pa.\n\n";
  if (st.contains("horizontal")) {
    const json& h = st["horizontal"];
    r += "Across the deposition direction (the sample turned by 90 degrees, gripped at its side columns): DEM " +
         num(h["dem_Pa"], "%.4g") + " Pa, continuum " + num(h["continuum_Pa"], "%.4g") + " Pa (" + pct(h["relative_error"]) +
         "). The DEM is " + num(h["dem_horizontal_over_vertical"], "%.3f") +
         " times stiffer across the deposition than along it. The isotropic law, on the same two block shapes, "
         "predicts " + num(h["continuum_Pa"].get<double>() / st["continuum_Pa"].get<double>(), "%.3f") +
         ".\n\n";
  }
  if (j["laws"].contains("wave_orthotropic") && st.contains("orthotropic_law")) {
    const json& o = j["laws"]["wave_orthotropic"]["C_Pa"];
    const json& fo = j["wave_fit_orthotropic"];
    r += "The orthotropic law `law_wave_orthotropic.json`, fitted through the continuum to the spectrum along and across "
         "(the sample turned, its right wall the driven base): C11 (across) = " + num(o.value("C11", NAN), "%.4g") +
         ", C22 (along) = " + num(o.value("C22", NAN), "%.4g") + ", C66 = " + num(o.value("C66", NAN), "%.4g") +
         ", C12 = " + num(o.value("C12", NAN), "%.4g") + " Pa (tied: four wave readings do not determine C12). DEM "
         "across the deposition: c_l " + num(fo["dem"]["c_l_across_m_s"]) + ", c_s " + num(fo["dem"]["c_s_across_m_s"]) +
         " m/s. It predicts the static stiffness along " + pct(st["orthotropic_law"]["relative_error"]);
    if (st.contains("horizontal") && st["horizontal"].contains("orthotropic_law"))
      r += " and across " + pct(st["horizontal"]["orthotropic_law"]["relative_error"]) +
           ". The DEM's two tests across disagree with each other. Its waves, by spectrum and by arrival alike, say the "
           "sample is softer across (C11 / C22 = " + num(o.value("C11", NAN) / o.value("C22", NAN), "%.2f") +
           "). Its static test says stiffer. No orthotropic law carries both: in uniaxial stress "
           "E_across / E_along = (C11 - C12^2 / C22) / (C22 - C12^2 / C11) = C11 / C22, whatever C12. It is not the "
           "grips: the gauge below, free of them, says the same. The waves carry something the static test does not: "
           "the mass of the weakly bonded disks of the deposit's rough free surface, which in the turned sample runs "
           "along the whole column. That is untested";
    r += ".\n\n";
  }
  if (st.contains("gauge")) {
    const json& g = st["gauge"];
    r += "Gauge stiffness (an extensometer: stress over the strain between the bands at a quarter and three quarters "
         "of the grip separation, free of the grips' end zones; dem/uniaxial.h): along DEM " +
         num(g["dem_Pa"], "%.4g") + " Pa, continuum " + pct(g["relative_error"]) + ", orthotropic law " +
         pct(g["orthotropic_law"]["relative_error"]);
    if (st.contains("horizontal") && st["horizontal"].contains("gauge")) {
      const json& h = st["horizontal"]["gauge"];
      r += "; across DEM " + num(h["dem_Pa"], "%.4g") + " Pa, continuum " + pct(h["relative_error"]) + ", orthotropic law " +
           pct(h["orthotropic_law"]["relative_error"]) + ". The DEM's gauge across / along is " +
           num(h["dem_Pa"].get<double>() / g["dem_Pa"].get<double>(), "%.2f");
    }
    r += ".\n\n";
  }
  if (j.contains("griffith")) {
    const json& lc = j["lattice_checks"];
    r += "## Square array law against the DEM's own uncracked tests\n\nDEM static C22 (8 x 59, grips) " +
         num(lc["dem_static_C22_Pa"], "%.5g") + " Pa (" + pct(lc["dem_static_C22_relative"]) + " from k_n); DEM lattice waves " +
         num(lc["dem_wave"]["c_l_m_s"]) + " / " + num(lc["dem_wave"]["c_s_m_s"]) + " m/s: C22 " + pct(lc["dem_wave_C22_relative"]) +
         ", C66 " + pct(lc["dem_wave_C66_relative"]) + " from the analytic values.\n\n";
    r += "## Strength against crack length, flat cracks\n\n| geometry | N | a (mm) | DEM (MPa) | continuum a+a0 (MPa) | err | "
         "continuum a (MPa) | Feddersen (MPa) |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : j["griffith"])
      r += "| " + g["geometry"].get<std::string>() + " | " + std::to_string(g["n_bonds"].get<int>()) + " | " +
           num(1e3 * g["half_length_m"].get<double>(), "%.3f") + " | " + num(g["dem_Pa"].get<double>() / 1e6, "%.3f") + " | " +
           num(g["continuum_Pa"].get<double>() / 1e6, "%.3f") + " | " + pct(g["relative_error"]) + " | " +
           (g.contains("continuum_no_a0_Pa") ? num(g["continuum_no_a0_Pa"].get<double>() / 1e6, "%.3f") : std::string("-")) + " | " + num(g["feddersen_Pa"].get<double>() / 1e6, "%.3f") +
           " |\n";
    if (j.contains("point_stress_law")) {
      const json& pl = j["point_stress_law"];
      r += "\n### Why the 8 x 59 array misses: a point-stress test\n\nThe large sample's strengths also follow a "
           "point-stress law, sigma_c = C sqrt(2 a r + r^2) / (a + r) (the opening stress a distance r ahead of the tip "
           "reaches C): C = " + num(pl["C_Pa"].get<double>() / 1e6, "%.4g") + " MPa, r = " +
           num(1e3 * pl["r_m"].get<double>(), "%.3g") + " mm (" + num(pl["r_spacings"], "%.2f") + " spacings), rms misfit " +
           num(100 * pl["rms_log_residual"].get<double>(), "%.2f") + " %. Carried to the 8 x 59 array by the continuum "
           "(its opening stress at r ahead of the tip, 32 elements per spacing):\n\n| N | DEM (MPa) | continuum, K with a0 | "
           "continuum, point stress |\n|---|---|---|---|\n";
      for (const auto& g : j["griffith"])
        if (g.contains("continuum_point_stress_Pa"))
          r += "| " + std::to_string(g["n_bonds"].get<int>()) + " | " + num(g["dem_Pa"].get<double>() / 1e6, "%.3f") + " | " +
               pct(g["relative_error"]) + " | " + pct(g["point_stress_relative_error"]) + " |\n";
      r += "\nBoth laws are fitted on the same large-sample data and agree there; on the strip only the point-stress law "
           "holds. The grips sit 3.5 spacings from the crack plane, so the field a fraction of a spacing ahead of the tip "
           "is not the K field (the non-singular terms are of order r / (H/2)): K with a0 carries a length scale that "
           "holds only where K dominates at the tip bond.\n";
    }
  }
  const json& ag = j["agreement"];
  const json& aa = j["agreement_arrival_law"];
  const json& ap = j["agreement_plane_wave_law"];
  if (j.contains("griffith")) r += "\nPlots: `strength_paper.png`, `strength_large.png`.\n";
  r += "\n## Against the targets\n\n"
       "- wave speeds within 3 % (main law, spectrum): same sample (fitted) c_l " + pct(ag["wave_c_l"]) + ", c_s " +
       pct(ag["wave_c_s"]) + "; twice as tall (predicted, mean of the seeds) c_l " + pct(ag["wave_tall_c_l"]) + ", c_s " +
       pct(ag["wave_tall_c_s"]) + ". By arrival: the arrival law " + pct(aa["wave_tall_c_l"]) + ", " +
       pct(aa["wave_tall_c_s"]) + "; the plane-wave law " + pct(ap["wave_tall_c_l"]) + ", " + pct(ap["wave_tall_c_s"]) +
       " on the tall samples\n"
       "- static stiffness within 5 % (predicted): " + pct(ag["static_stiffness"]) + " grip to grip, " +
       pct(ag["static_gauge"]) + " by the extensometer (arrival law: " + pct(aa["static_stiffness"]) +
       "; plane-wave law: " + pct(ap["static_stiffness"]) + ", grip to grip)\n";
  if (!ag["paper_flat_N_ge_6_max_abs"].is_null())
    r += "- 8 x 59 strength within 10 % for N >= 6: largest |error| " +
         num(100 * ag["paper_flat_N_ge_6_max_abs"].get<double>(), "%.1f") + " % (Griffith law with a0); " +
         (ag["paper_flat_point_stress_max_abs"].is_null()
              ? std::string("-")
              : num(100 * ag["paper_flat_point_stress_max_abs"].get<double>(), "%.1f")) +
         " % (point-stress law, N = 6, 13, 25)\n";
  r += "\nWall time " + num(j["wall_s"], "%.1f") + " s.\n";
  return r;
}

}  // namespace granlab::app
