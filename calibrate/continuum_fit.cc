#include "calibrate/continuum_fit.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <sstream>
#include <utility>

#include <ceres/ceres.h>
#include <Eigen/Dense>

#include "calibrate/continuum_wave_residual.h"
#include "calibrate/simulation_cache.h"
#include "continuum/elastic_operator.h"
#include "continuum/experiments.h"
#include "continuum/material.h"
#include "continuum/mesh.h"
#include "calibrate/solve.h"
#include "core/errors.h"
#include "core/parallel.h"

namespace granlab::calibrate {

using nlohmann::json;

const char* to_string(FrontSign f) { return f == FrontSign::kDrive ? "drive" : "estimator"; }
const char* to_string(WaveReading r) { return r == WaveReading::kSpectrum ? "spectrum" : "arrival"; }

Law law_of(const IsotropicConstants& k, double rho_kg_m3) {
  return isotropic_law(k.E_over_rho_m2_s2 * rho_kg_m3, k.nu, rho_kg_m3);
}

namespace {

std::string num(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

// Covariance of the mean readings from the plane-wave fit's weights (fit_elastic): the
// errors of the mean and, with "sample_covariance", the rows' correlation.
Eigen::Matrix2d mean_covariance(const ElasticFit& f) {
  const double sl = f.c_l_m_s.sigma.value_or(0.0), ss = f.c_s_m_s.sigma.value_or(0.0);
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  S(0, 0) = sl * sl;
  S(1, 1) = ss * ss;
  if (f.weights == "sample_covariance" && f.speed_correlation) S(0, 1) = S(1, 0) = *f.speed_correlation * sl * ss;
  return S;
}

}  // namespace

ContinuumWaveSetup wave_setup(const std::string& wave_scene_path, const BlockSpec& b, FrontSign front,
                              WaveReading reading) {
  if (!(b.width_m > 0 && b.height_m > 0 && b.element_m > 0 && b.drive_s > 0 && b.duration_s > b.drive_s))
    throw InputError("continuum fit: block " + num(b.width_m) + " x " + num(b.height_m) + " m, element " +
                     num(b.element_m) + " m, drive " + num(b.drive_s) + " s, record " + num(b.duration_s) +
                     " s; allowed: all positive, the record longer than the drive");
  // ny a multiple of the band count: every band boundary on a row of nodes, so each band's
  // nodes sit at the same offset from its nominal centre (a non-integer number of rows per band
  // moves the band centres by up to half a row, about 1 % on the speed at 0.5 mm).
  const int bands = continuum::read_scene(wave_scene_path).region_count;
  const int nx = std::max(4, int(std::lround(b.width_m / b.element_m)));
  const int ny = bands * std::max(2, int(std::lround(b.height_m / (b.element_m * bands))));
  using continuum::real_override;
  std::vector<std::string> ov = {real_override("geometry.width_m", b.width_m), real_override("geometry.height_m", b.height_m),
                                 continuum::integer_override("geometry.nx", nx), continuum::integer_override("geometry.ny", ny),
                                 real_override("drive.duration_s", b.drive_s), real_override("time.duration_s", b.duration_s),
                                 "time.sample_every=1"};
  ContinuumWaveSetup s;
  s.p = continuum::read_scene(wave_scene_path, ov);
  ov.push_back("experiment.kind=wave_s");
  s.s = continuum::read_scene(wave_scene_path, ov);
  s.front = front;
  s.reading = reading;
  return s;
}

analysis::WaveSpeeds read_record(const analysis::WaveRecord& record, double drive_sign, FrontSign front,
                                 const analysis::EstimatorOptions& options) {
  analysis::WaveRecord r = record;
  r.drive_sign = front == FrontSign::kDrive ? drive_sign : 0.0;
  return analysis::estimate_wave_speeds(r, options);
}

double wave_stable_step(const Law& law, const ContinuumWaveSetup& setup) {
  const continuum::Scene& s = setup.p;
  const continuum::Mesh mesh = continuum::block_under_outline(s.width_m, s.top_outline_m, s.nx, s.ny, s.pattern);
  return continuum::ElasticOperator(mesh, continuum::material(law, s.plane)).stable_step();
}

double wave_stable_step(const IsotropicConstants& k, double rho, const ContinuumWaveSetup& setup) {
  return wave_stable_step(law_of(k, rho), setup);
}

std::vector<ContinuumReading> continuum_readings(const std::vector<ReadingTask>& tasks) {
  // The fraction of each law's stable step that dt_s is (the scenes' fraction when dt_s = 0),
  // then the runs: 2 k is task k's P test, 2 k + 1 its S test.
  const std::size_t n = tasks.size();
  const std::vector<double> fraction = parallel::map<double>(n, [&](std::size_t k) {
    const ReadingTask& t = tasks[k];
    return t.dt_s > 0 ? t.dt_s / (t.stable_dt_s > 0 ? t.stable_dt_s : wave_stable_step(*t.law, *t.setup))
                      : t.setup->p.dt_fraction;
  });
  std::vector<std::exception_ptr> failed(2 * n);
  const std::vector<continuum::WaveRun> runs = parallel::map<continuum::WaveRun>(2 * n, [&](std::size_t i) {
    const ReadingTask& t = tasks[i / 2];
    continuum::Scene scene = i % 2 ? t.setup->s : t.setup->p;
    scene.dt_fraction = fraction[i / 2];
    try {
      return continuum::run_wave(*t.law, scene);
    } catch (...) {
      failed[i] = std::current_exception();
      return continuum::WaveRun{};
    }
  });
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  std::vector<ContinuumReading> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const ContinuumWaveSetup& setup = *tasks[k].setup;
    const continuum::WaveRun &wp = runs[2 * k], &ws = runs[2 * k + 1];
    ContinuumReading& r = out[k];
    r.dt_fraction = fraction[k];
    r.dt_s = wp.dt_s;
    r.p = read_record(wp.record, -1.0, setup.front, setup.estimator);
    r.s = read_record(ws.record, +1.0, setup.front, setup.estimator);
    r.arrival = {r.p.arrival_m_s, r.s.arrival_m_s};
    r.spectrum = {r.p.spectrum_m_s, r.s.spectrum_m_s};
    r.plane_wave = {wp.expected_m_s, ws.expected_m_s};
    r.p_record = wp.record;
    r.s_record = ws.record;
  }
  return out;
}

ContinuumReading continuum_reading(const Law& law, const ContinuumWaveSetup& setup, double dt_s) {
  return continuum_readings({{&law, &setup, dt_s}})[0];
}

ContinuumReading continuum_reading(const IsotropicConstants& k, double rho, const ContinuumWaveSetup& setup,
                                   double dt_s) {
  return continuum_reading(law_of(k, rho), setup, dt_s);
}

namespace {

using SpeedCache = SimulationCache<std::pair<double, double>, WaveSpeeds>;

std::string describe_reading(const ContinuumWaveSetup& setup) {
  return std::string("physical speeds through the continuum: E, nu such that the continuum, on the DEM "
                     "sample's block (") +
         num(setup.p.width_m) + " x " + num(setup.p.height_m) + " m, " + std::to_string(setup.p.nx) + " x " +
         std::to_string(setup.p.ny) + " cells), in the same wave test, read by the same estimator (" +
         (setup.reading == WaveReading::kSpectrum
              ? std::string("spectrum: c = 4 L / T of the fundamental ringing, the long-wave reading")
              : std::string("arrival regression, ") +
                    (setup.front == FrontSign::kDrive ? "front moving with the drive" : "shared estimator unchanged")) +
         "), gives the DEM's mean " + to_string(setup.reading) + " speeds";
}

// The continuum as a function of (nu, E/rho), remembered: Ceres asks for the same points again
// (the Jacobian at the solution, then the covariance); its central differences run side by
// side (calibrate/simulation_cache.h). No reading outside the admissible range of nu, E > 0,
// or where dt exceeds max_fraction of the law's stable step.
std::shared_ptr<SpeedCache> continuum_model(double rho, double dt, double max_fraction, const ContinuumWaveSetup& setup,
                                            int* runs) {
  return std::make_shared<SpeedCache>(
      [rho, dt, max_fraction, &setup](const std::pair<double, double>& key) {
        const IsotropicConstants k{key.first, key.second};
        SpeedCache::Outcome out;
        if (!(k.nu > -1.0 && k.nu < 0.5 && k.E_over_rho_m2_s2 > 0.0)) return out;
        // The stable step found once, for the check and the reading's step fraction.
        const Law law = law_of(k, rho);
        const double stable = wave_stable_step(law, setup);
        if (dt <= max_fraction * stable) {
          out.runs = 2;
          try {
            const ContinuumReading r = continuum_readings({{&law, &setup, dt, stable}})[0];
            const WaveSpeeds& c = r.speeds(setup.reading);
            if (std::isfinite(c.c_l_m_s) && std::isfinite(c.c_s_m_s)) out.value = c;
          } catch (const UnstableError&) {
          }
        }
        return out;
      },
      runs);
}

// A start near the solution: the block's geometry factors g = c_cont / c_plane_wave move
// slowly with the law, so c_plane_wave <- c_plane_wave * c_dem / c_cont is a fixed-point
// iteration towards it. From the plane-wave start the spectrum reading is about 20 % off
// (the block's lowest S mode is not a shear column); a trial law that far away can ring in
// another lowest mode, and Ceres would then chase a jump. Each pass is one P + S run.
IsotropicConstants fixed_point(const ContinuumSpeedModel& model, const ElasticFit& pw, const IsotropicConstants& start,
                               const WaveSpeeds& at_start, int passes) {
  IsotropicConstants x0 = start;
  WaveSpeeds at_x0 = at_start;
  for (int pass = 0; pass < passes; ++pass) {
    const WaveSpeeds pw_speeds = speeds_from_isotropic(x0);
    const std::optional<IsotropicConstants> next = isotropic_from_speeds(
        {pw_speeds.c_l_m_s * pw.c_l_m_s.value / at_x0.c_l_m_s, pw_speeds.c_s_m_s * pw.c_s_m_s.value / at_x0.c_s_m_s});
    if (!next) break;
    const std::optional<WaveSpeeds> at_next = model(*next);
    if (!at_next) break;
    x0 = *next;
    at_x0 = *at_next;
  }
  return x0;
}

// The Ceres fit of (nu, x = E / rho / ref) from x0, its estimates and their errors into fit.
void solve_scaled(const std::shared_ptr<SpeedCache>& cache, const ContinuumSpeedModel& model, const IsotropicConstants& x0,
                  double ref, const ContinuumFitOptions& options, ContinuumElasticFit& fit) {
  const ElasticFit& pw = fit.plane_wave;
  FitSummary& fs = fit.summary;
  const double rho = pw.rho_bulk_kg_m3.value;
  const Eigen::Matrix2d S = Eigen::Matrix2d(mean_covariance(pw).llt().matrixL()).inverse();
  double nu = x0.nu, x = x0.E_over_rho_m2_s2 / ref;
  ceres::Problem problem;
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = options.relative_step;
  // The residual's parameters (nu, x) as the simulation's inputs (nu, x ref), the same products
  // the residual forms, so prefetched points are found again bit for bit.
  auto prefetch = std::make_shared<CentralDifferencePrefetch>(
      [cache, ref](const std::vector<std::vector<double>>& points) {
        std::vector<std::pair<double, double>> keys;
        for (const auto& q : points) keys.push_back({q[0], q[1] * ref});
        cache->prefetch(keys);
      },
      options.relative_step);
  problem.AddResidualBlock(new ceres::NumericDiffCostFunction<ContinuumWaveResidual, ceres::CENTRAL, 2, 1, 1>(
                               new ContinuumWaveResidual(model, {pw.c_l_m_s.value, pw.c_s_m_s.value}, S, ref, prefetch),
                               ceres::TAKE_OWNERSHIP, 2, nd),
                           nullptr, &nu, &x);
  problem.SetParameterLowerBound(&nu, 0, -1.0 + 1e-9);
  problem.SetParameterUpperBound(&nu, 0, 0.5 - 1e-9);
  problem.SetParameterLowerBound(&x, 0, 1e-6);
  fs.diagnostics = pw.summary.diagnostics;
  fs.sigma_basis = "weights from the DEM's spread over rows (" + pw.weights +
                   "), errors of the mean, no chi^2 rescaling; E adds the error of the mean rho_bulk";
  const detail::ThroughSimulation solved = detail::solve_through_simulation(
      problem, {{&nu, 1}, {&x, 1}}, 2, {options.max_iterations, options.function_tolerance, options.chi2_target},
      "elastic_continuum", fs);
  if (!solved.usable) return;
  std::optional<double> s_nu, s_x;
  if (const auto& c = solved.covariance) {
    s_nu = std::sqrt(std::max(0.0, (*c)(0, 0)));
    s_x = std::sqrt(std::max(0.0, (*c)(1, 1)));
  }
  fit.nu = Estimate{nu, s_nu};
  fit.E_over_rho_m2_s2 = Estimate{x * ref, std::nullopt};
  if (s_x) fit.E_over_rho_m2_s2->sigma = *s_x * ref;
  fit.E_Pa = Estimate{x * ref * rho, std::nullopt};
  if (fit.E_over_rho_m2_s2->sigma) {
    const double a = rho * *fit.E_over_rho_m2_s2->sigma, b = x * ref * pw.rho_bulk_kg_m3.sigma.value_or(0.0);
    fit.E_Pa->sigma = std::sqrt(a * a + b * b);
  }
  const IsotropicConstants solution{nu, x * ref};
  if (const auto c = model(solution)) fit.continuum_at_fit = *c;
  fit.plane_wave_at_fit = speeds_from_isotropic(solution);
}

}  // namespace

ContinuumElasticFit fit_elastic_through_continuum(const std::vector<WaveMeasurement>& rows,
                                                  const ContinuumWaveSetup& setup,
                                                  const ContinuumFitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ContinuumElasticFit fit;
  fit.reading = describe_reading(setup);
  fit.plane_wave = fit_elastic(rows, options.elastic);
  const ElasticFit& pw = fit.plane_wave;
  FitSummary& fs = fit.summary;
  fit.rho_bulk_kg_m3 = pw.rho_bulk_kg_m3;
  fit.c_l_m_s = pw.c_l_m_s;
  fit.c_s_m_s = pw.c_s_m_s;
  if (!pw.nu || !pw.E_over_rho_m2_s2) {
    fs.diagnostics = pw.summary.diagnostics;
    fs.diagnostics.push_back("elastic_continuum: the plane-wave fit determines no start; nothing is determined");
    return fit;
  }
  const double rho = pw.rho_bulk_kg_m3.value;
  const IsotropicConstants start{pw.nu->value, pw.E_over_rho_m2_s2->value};
  // One fixed step for every run: the scenes' fraction of the start law's stable step.
  fit.dt_s = options.dt_s > 0 ? options.dt_s : setup.p.dt_fraction * wave_stable_step(start, rho, setup);
  const std::shared_ptr<SpeedCache> cache =
      continuum_model(rho, fit.dt_s, options.max_dt_fraction, setup, &fit.continuum_runs);
  ContinuumSpeedModel model = [cache](const IsotropicConstants& k) { return (*cache)({k.nu, k.E_over_rho_m2_s2}); };
  const std::optional<WaveSpeeds> at_start = model(start);
  if (!at_start) {
    fs.diagnostics.push_back("elastic_continuum: the continuum gives no " + std::string(to_string(setup.reading)) +
                             " speeds with the start law; nothing is determined");
    return fit;
  }
  fit.continuum_at_start = *at_start;
  const IsotropicConstants x0 = fixed_point(model, pw, start, *at_start, options.fixed_point_passes);
  solve_scaled(cache, model, x0, start.E_over_rho_m2_s2, options, fit);
  fit.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return fit;
}

json fit_to_json(const ContinuumElasticFit& f) {
  auto est = [](const std::optional<Estimate>& e) -> json {
    if (!e) return nullptr;
    json j = {{"value", e->value}};
    if (e->sigma) j["sigma"] = *e->sigma;
    return j;
  };
  auto speeds = [](const WaveSpeeds& c) { return json{{"c_l_m_s", c.c_l_m_s}, {"c_s_m_s", c.c_s_m_s}}; };
  json summary = {{"converged", f.summary.converged}, {"iterations", f.summary.iterations},
                  {"n_residuals", f.summary.n_residuals}, {"n_parameters", f.summary.n_parameters},
                  {"rank", f.summary.rank},           {"chi2", f.summary.chi2},
                  {"sigma_basis", f.summary.sigma_basis}, {"diagnostics", f.summary.diagnostics}};
  return {{"model", "isotropic plane strain, through the continuum (calibrate/continuum_fit.h)"},
          {"convention", f.reading},
          {"nu", est(f.nu)},
          {"E_over_rho_m2_s2", est(f.E_over_rho_m2_s2)},
          {"E_Pa", est(f.E_Pa)},
          {"rho_bulk_kg_m3", est(f.rho_bulk_kg_m3)},
          {"dem_c_l_m_s", est(f.c_l_m_s)},
          {"dem_c_s_m_s", est(f.c_s_m_s)},
          {"continuum_at_start", speeds(f.continuum_at_start)},
          {"continuum_at_fit", speeds(f.continuum_at_fit)},
          {"plane_wave_at_fit", speeds(f.plane_wave_at_fit)},
          {"start", {{"nu", est(f.plane_wave.nu)}, {"E_Pa", est(f.plane_wave.E_Pa)},
                     {"what", "the plane-wave fit (Eqs. 2-3 on the same rows)"}}},
          {"dt_s", f.dt_s},
          {"continuum_runs", f.continuum_runs},
          {"wall_s", f.wall_s},
          {"summary", summary}};
}

Law law_from_fit(const ContinuumElasticFit& fit, Provenance provenance) {
  Law law;
  law.E_Pa = fit.E_Pa;
  law.nu = fit.nu;
  law.rho_bulk_kg_m3 = fit.rho_bulk_kg_m3;
  law.diagnostics = fit.summary.diagnostics;
  law.diagnostics.push_back("E_Pa, nu: " + fit.reading);
  law.provenance = std::move(provenance);
  law.provenance.fits["elastic_continuum"] = fit_to_json(fit);
  return law;
}

}  // namespace granlab::calibrate
