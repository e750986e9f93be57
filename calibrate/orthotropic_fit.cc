#include "calibrate/orthotropic_fit.h"

#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include <ceres/ceres.h>

#include "calibrate/orthotropic_wave_residual.h"
#include "calibrate/simulation_cache.h"
#include "calibrate/solve.h"
#include "calibrate/stats.h"
#include "core/elastic.h"
#include "core/errors.h"
#include "core/law.h"

namespace granlab::calibrate {

using nlohmann::json;

namespace {

// Mean and standard error of the mean of one column of rows. One row (or identical rows)
// has no spread to weigh by: 1 % of the reading stands in.
std::pair<double, double> mean_se(const std::vector<WaveMeasurement>& rows, double WaveMeasurement::*field) {
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(r.*field);
  const double m = detail::mean(v), sd = detail::sample_std(v);
  return {m, sd > 0 ? sd / std::sqrt(double(v.size())) : 0.01 * std::abs(m)};
}

bool positive_definite(const std::array<double, 4>& C) {
  return C[0] > 0 && C[1] > 0 && C[3] > 0 && C[0] * C[1] > C[2] * C[2];
}

using Stiffness = std::array<double, 4>;  // C11, C22, C12, C66 over rho
using Cache = SimulationCache<Stiffness, std::array<double, 4>>;

// The DEM's mean speeds along and across and their standard errors, the mean bulk density.
void dem_means(const std::vector<WaveMeasurement>& along, const std::vector<WaveMeasurement>& across,
               ContinuumOrthotropicFit& fit) {
  std::vector<double> rhos;
  for (const auto& r : along) rhos.push_back(r.rho_bulk_kg_m3);
  const double rho = detail::mean(rhos);
  fit.rho_bulk_kg_m3 = {rho, along.size() > 1 ? std::optional<double>(detail::sample_std(rhos) / std::sqrt(double(along.size())))
                                              : std::nullopt};
  const auto [vl, vl_se] = mean_se(along, &WaveMeasurement::c_l_m_s);
  const auto [vs, vs_se] = mean_se(along, &WaveMeasurement::c_s_m_s);
  const auto [hl, hl_se] = mean_se(across, &WaveMeasurement::c_l_m_s);
  const auto [hs, hs_se] = mean_se(across, &WaveMeasurement::c_s_m_s);
  fit.dem = {vl, vs, hl, hs};
  fit.dem_se = {vl_se, vs_se, hl_se, hs_se};
}

// The start, per unit density: plane strain lambda + 2 mu, lambda, mu of (E, nu). The same
// stiffness as elastic::plane_strain_stiffness, but summed as lambda + 2 mu, which rounds
// differently from its E (1 - nu) / ((1 + nu)(1 - 2 nu)): the fitted law's numbers follow
// from this start, so it keeps its own form.
Stiffness start_stiffness(const IsotropicConstants& start) {
  const double E = start.E_over_rho_m2_s2, nu = start.nu;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = elastic::shear_modulus(E, nu);
  return {lambda + 2 * mu, lambda + 2 * mu, lambda, mu};
}

Law law_at(const Stiffness& C, double rho) { return orthotropic_law(C[0] * rho, C[1] * rho, C[2] * rho, C[3] * rho, rho); }

// The continuum as a function of C / rho, remembered, its central differences side by side
// (calibrate/simulation_cache.h): the four runs (P and S, along and across) at the fixed step
// dt, none where the law is not positive definite or dt exceeds max_fraction of a stable step.
std::shared_ptr<Cache> continuum_model(double rho, double dt, double max_fraction, const ContinuumWaveSetup& along,
                                       const ContinuumWaveSetup& across, int* runs) {
  const WaveReading reading = along.reading;
  return std::make_shared<Cache>(
      [=, &along, &across](const Stiffness& C) {
        Cache::Outcome out;
        if (!positive_definite(C)) return out;
        const Law v = law_at(C, rho), h = turned(v);
        // The stable steps found once, for the check and the readings' step fractions.
        const double stable_v = wave_stable_step(v, along);
        if (dt > max_fraction * stable_v) return out;
        const double stable_h = wave_stable_step(h, across);
        if (dt > max_fraction * stable_h) return out;
        try {
          const std::vector<ContinuumReading> r = continuum_readings({{&v, &along, dt, stable_v}, {&h, &across, dt, stable_h}});
          const WaveSpeeds a = r[0].speeds(reading), c = r[1].speeds(reading);
          out.runs = 4;
          const std::array<double, 4> y = {a.c_l_m_s, a.c_s_m_s, c.c_l_m_s, c.c_s_m_s};
          if (std::isfinite(y[0]) && std::isfinite(y[1]) && std::isfinite(y[2]) && std::isfinite(y[3])) out.value = y;
        } catch (const UnstableError&) {
          out.runs = 4;
        }
        return out;
      },
      runs);
}

// Fixed-point passes on the direct constants from C0 (its reading `at`): c^2 scales with the
// stiffness it reads. C0 and at end at the last pass that gave a reading.
void fixed_point(const OrthotropicSpeedModel& model, const std::array<double, 4>& dem, int passes, Stiffness& C0,
                 std::array<double, 4>& at) {
  for (int pass = 0; pass < passes; ++pass) {
    Stiffness C = C0;
    const double rv = dem[0] / at[0], rh = dem[2] / at[2];
    const double rs = 0.5 * (dem[1] / at[1] + dem[3] / at[3]);
    C[1] *= rv * rv;
    C[0] *= rh * rh;
    C[3] *= rs * rs;
    C[2] *= std::sqrt(rv * rv * rh * rh);  // keep C12 / sqrt(C11 C22)
    const std::optional<std::array<double, 4>> next = model(C);
    if (!next) break;
    C0 = C;
    at = *next;
  }
}

// The Ceres fit of x = C / C_ref (C12 tied to C11 and C22 unless options.free_c12), its
// estimates and their standard errors into fit.
void solve_scaled(const std::shared_ptr<Cache>& cache, const OrthotropicSpeedModel& model, const Stiffness& C_ref,
                  double rho, const OrthotropicFitOptions& options, ContinuumOrthotropicFit& fit) {
  FitSummary& fs = fit.summary;
  double x[4] = {1, 1, 1, 1};
  const bool tied = !options.free_c12;
  auto prefetch = std::make_shared<CentralDifferencePrefetch>(
      [cache, C_ref, tied](const std::vector<std::vector<double>>& points) {
        std::vector<Stiffness> keys;
        for (const auto& q : points) keys.push_back(OrthotropicWaveResidual::stiffness(q.data(), C_ref, tied));
        cache->prefetch(keys);
      },
      options.relative_step);
  ceres::Problem problem;
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = options.relative_step;
  problem.AddResidualBlock(new ceres::NumericDiffCostFunction<OrthotropicWaveResidual, ceres::CENTRAL, 4, 4>(
                               new OrthotropicWaveResidual(model, fit.dem, fit.dem_se, C_ref, tied, prefetch),
                               ceres::TAKE_OWNERSHIP, 4, nd),
                           nullptr, x);
  if (tied) problem.SetManifold(x, new ceres::SubsetManifold(4, {2}));
  fs.sigma_basis = "weights: the standard errors of the DEM's mean readings over packings; errors of the mean, no chi^2 "
                   "rescaling; the constants' errors exclude that of rho_bulk";
  const detail::ThroughSimulation solved = detail::solve_through_simulation(
      problem, {{x, 4}}, tied ? 3 : 4, {options.max_iterations, options.function_tolerance, options.chi2_target},
      "orthotropic_continuum", fs);
  if (!solved.usable) return;
  std::optional<std::array<double, 4>> sx;
  if (const auto& c = solved.covariance) {
    sx = std::array<double, 4>{};
    for (int k = 0; k < 4; ++k) (*sx)[k] = std::sqrt(std::max(0.0, (*c)(k, k)));
  }
  if (tied) {
    // C12 = sqrt(x11 x22) C12_ref: its error by propagation, d x12 = (x22 dx11 + x11 dx22) / (2 x12).
    x[2] = std::sqrt(x[0] * x[1]);
    if (sx) {
      const Eigen::MatrixXd& c = *solved.covariance;
      const double g0 = x[1] / (2 * x[2]), g1 = x[0] / (2 * x[2]);
      (*sx)[2] = std::sqrt(std::max(0.0, g0 * g0 * c(0, 0) + g1 * g1 * c(1, 1) + 2 * g0 * g1 * c(0, 1)));
    }
    fs.diagnostics.push_back("orthotropic_continuum: C12 tied to C11 and C22 at the start law's coupling "
                             "C12 / sqrt(C11 C22) = " + std::to_string(C_ref[2] / std::sqrt(C_ref[0] * C_ref[1])) +
                             " (the four wave readings do not determine it)");
  }
  std::optional<Estimate>* out[4] = {&fit.C11_Pa, &fit.C22_Pa, &fit.C12_Pa, &fit.C66_Pa};
  for (int k = 0; k < 4; ++k) {
    *out[k] = Estimate{x[k] * C_ref[k] * rho, std::nullopt};
    if (sx) (*out[k])->sigma = (*sx)[k] * C_ref[k] * rho;
  }
  if (const auto y = model({x[0] * C_ref[0], x[1] * C_ref[1], x[2] * C_ref[2], x[3] * C_ref[3]})) fit.continuum_at_fit = *y;
}

}  // namespace

Law turned(const Law& law) {
  Law t = law;
  std::swap(t.C11_Pa, t.C22_Pa);
  return t;
}

ContinuumOrthotropicFit fit_orthotropic_through_continuum(const std::vector<WaveMeasurement>& along,
                                                          const std::vector<WaveMeasurement>& across,
                                                          const ContinuumWaveSetup& along_setup,
                                                          const ContinuumWaveSetup& across_setup,
                                                          const IsotropicConstants& start,
                                                          const OrthotropicFitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ContinuumOrthotropicFit fit;
  if (along.empty() || across.empty())
    throw InputError("orthotropic fit: needs wave readings along and across the deposition (got " +
                     std::to_string(along.size()) + " and " + std::to_string(across.size()) + " rows)");
  fit.reading = std::string("C11 (across), C22 (along), C12, C66 such that the continuum, on each test's block, read "
                            "by the same estimator (") + to_string(along_setup.reading) +
                "), gives the DEM's mean speeds along and across the deposition";
  dem_means(along, across, fit);
  const double rho = fit.rho_bulk_kg_m3.value;
  Stiffness C0 = start_stiffness(start);
  // One fixed step for every run: the along setup's fraction of the start law's stable step
  // on the smaller of the two stable steps (the two blocks share the element size).
  fit.dt_s = options.dt_s > 0 ? options.dt_s
                              : along_setup.p.dt_fraction * std::min(wave_stable_step(law_at(C0, rho), along_setup),
                                                                     wave_stable_step(turned(law_at(C0, rho)), across_setup));
  const std::shared_ptr<Cache> cache =
      continuum_model(rho, fit.dt_s, options.max_dt_fraction, along_setup, across_setup, &fit.continuum_runs);
  OrthotropicSpeedModel model = [cache](const Stiffness& C) { return (*cache)(C); };
  std::optional<std::array<double, 4>> at = model(C0);
  if (!at) {
    fit.summary.diagnostics.push_back("orthotropic_continuum: the continuum gives no readings with the start law; nothing is determined");
    return fit;
  }
  fit.continuum_at_start = *at;
  fixed_point(model, fit.dem, options.fixed_point_passes, C0, *at);
  solve_scaled(cache, model, C0, rho, options, fit);
  fit.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return fit;
}

json fit_to_json(const ContinuumOrthotropicFit& f) {
  auto est = [](const std::optional<Estimate>& e) -> json {
    if (!e) return nullptr;
    json j = {{"value", e->value}};
    if (e->sigma) j["sigma"] = *e->sigma;
    return j;
  };
  auto four = [](const std::array<double, 4>& a) {
    return json{{"c_l_along_m_s", a[0]}, {"c_s_along_m_s", a[1]}, {"c_l_across_m_s", a[2]}, {"c_s_across_m_s", a[3]}};
  };
  return {{"model", "orthotropic plane stiffness through the continuum (calibrate/orthotropic_fit.h); x across, y along "
                    "the deposition"},
          {"convention", f.reading},
          {"C11_Pa", est(f.C11_Pa)},
          {"C22_Pa", est(f.C22_Pa)},
          {"C12_Pa", est(f.C12_Pa)},
          {"C66_Pa", est(f.C66_Pa)},
          {"rho_bulk_kg_m3", est(f.rho_bulk_kg_m3)},
          {"dem", four(f.dem)},
          {"dem_standard_error", four(f.dem_se)},
          {"continuum_at_start", four(f.continuum_at_start)},
          {"continuum_at_fit", four(f.continuum_at_fit)},
          {"dt_s", f.dt_s},
          {"continuum_runs", f.continuum_runs},
          {"wall_s", f.wall_s},
          {"summary", {{"converged", f.summary.converged}, {"iterations", f.summary.iterations},
                       {"chi2", f.summary.chi2}, {"rank", f.summary.rank},
                       {"sigma_basis", f.summary.sigma_basis}, {"diagnostics", f.summary.diagnostics}}}};
}

Law law_from_fit(const ContinuumOrthotropicFit& fit, Provenance provenance) {
  Law law;
  law.C11_Pa = fit.C11_Pa;
  law.C22_Pa = fit.C22_Pa;
  law.C12_Pa = fit.C12_Pa;
  law.C66_Pa = fit.C66_Pa;
  law.rho_bulk_kg_m3 = fit.rho_bulk_kg_m3;
  law.diagnostics = fit.summary.diagnostics;
  law.diagnostics.push_back("C_Pa: " + fit.reading);
  law.provenance = std::move(provenance);
  law.provenance.fits["orthotropic_continuum"] = fit_to_json(fit);
  return law;
}

}  // namespace granlab::calibrate
