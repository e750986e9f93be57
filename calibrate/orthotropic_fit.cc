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
  FitSummary& fs = fit.summary;
  if (along.empty() || across.empty())
    throw InputError("orthotropic fit: needs wave readings along and across the deposition (got " +
                     std::to_string(along.size()) + " and " + std::to_string(across.size()) + " rows)");
  fit.reading = std::string("C11 (across), C22 (along), C12, C66 such that the continuum, on each test's block, read "
                            "by the same estimator (") + to_string(along_setup.reading) +
                "), gives the DEM's mean speeds along and across the deposition";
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

  // The start, per unit density: plane strain lambda + 2 mu, lambda, mu of (E, nu). The same
  // stiffness as elastic::plane_strain_stiffness, but summed as lambda + 2 mu, which rounds
  // differently from its E (1 - nu) / ((1 + nu)(1 - 2 nu)): the fitted law's numbers follow
  // from this start, so it keeps its own form.
  const double E = start.E_over_rho_m2_s2, nu = start.nu;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = elastic::shear_modulus(E, nu);
  std::array<double, 4> C0 = {lambda + 2 * mu, lambda + 2 * mu, lambda, mu};
  auto law = [rho](const std::array<double, 4>& C) {
    return orthotropic_law(C[0] * rho, C[1] * rho, C[2] * rho, C[3] * rho, rho);
  };
  // One fixed step for every run: the along setup's fraction of the start law's stable step
  // on the smaller of the two stable steps (the two blocks share the element size).
  fit.dt_s = options.dt_s > 0 ? options.dt_s
                              : along_setup.p.dt_fraction * std::min(wave_stable_step(law(C0), along_setup), wave_stable_step(turned(law(C0)), across_setup));

  // The continuum as a function of C / rho, remembered, its central differences side by side
  // (calibrate/simulation_cache.h).
  const double dt = fit.dt_s, max_fraction = options.max_dt_fraction;
  const WaveReading reading = along_setup.reading;
  using Cache = SimulationCache<std::array<double, 4>, std::array<double, 4>>;
  auto cache = std::make_shared<Cache>(
      [=, &along_setup, &across_setup](const std::array<double, 4>& C) {
        Cache::Outcome out;
        if (!positive_definite(C)) return out;
        const Law v = law(C), h = turned(v);
        // The stable steps found once, for the check and the readings' step fractions.
        const double stable_v = wave_stable_step(v, along_setup);
        if (dt > max_fraction * stable_v) return out;
        const double stable_h = wave_stable_step(h, across_setup);
        if (dt > max_fraction * stable_h) return out;
        try {
          // The four runs (P and S, along and across) side by side.
          const std::vector<ContinuumReading> r =
              continuum_readings({{&v, &along_setup, dt, stable_v}, {&h, &across_setup, dt, stable_h}});
          const WaveSpeeds a = r[0].speeds(reading), c = r[1].speeds(reading);
          out.runs = 4;
          const std::array<double, 4> y = {a.c_l_m_s, a.c_s_m_s, c.c_l_m_s, c.c_s_m_s};
          if (std::isfinite(y[0]) && std::isfinite(y[1]) && std::isfinite(y[2]) && std::isfinite(y[3])) out.value = y;
        } catch (const UnstableError&) {
          out.runs = 4;
        }
        return out;
      },
      &fit.continuum_runs);
  OrthotropicSpeedModel model = [cache](const std::array<double, 4>& C) { return (*cache)(C); };
  std::optional<std::array<double, 4>> at = model(C0);
  if (!at) {
    fs.diagnostics.push_back("orthotropic_continuum: the continuum gives no readings with the start law; nothing is determined");
    return fit;
  }
  fit.continuum_at_start = *at;
  // Fixed-point passes on the direct constants: c^2 scales with the stiffness it reads.
  for (int pass = 0; pass < options.fixed_point_passes; ++pass) {
    std::array<double, 4> C = C0;
    const double rv = vl / (*at)[0], rh = hl / (*at)[2];
    const double rs = 0.5 * (vs / (*at)[1] + hs / (*at)[3]);
    C[1] *= rv * rv;
    C[0] *= rh * rh;
    C[3] *= rs * rs;
    C[2] *= std::sqrt(rv * rv * rh * rh);  // keep C12 / sqrt(C11 C22)
    const std::optional<std::array<double, 4>> next = model(C);
    if (!next) break;
    C0 = C;
    at = next;
  }

  const std::array<double, 4> C_ref = C0;
  double x[4] = {1, 1, 1, 1};
  const bool tied = !options.free_c12;
  auto prefetch = std::make_shared<CentralDifferencePrefetch>(
      [cache, C_ref, tied](const std::vector<std::vector<double>>& points) {
        std::vector<std::array<double, 4>> keys;
        for (const auto& q : points) keys.push_back(OrthotropicWaveResidual::stiffness(q.data(), C_ref, tied));
        cache->prefetch(keys);
      },
      options.relative_step);
  ceres::Problem problem;
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = options.relative_step;
  problem.AddResidualBlock(new ceres::NumericDiffCostFunction<OrthotropicWaveResidual, ceres::CENTRAL, 4, 4>(
                               new OrthotropicWaveResidual(model, fit.dem, fit.dem_se, C_ref, !options.free_c12, prefetch),
                               ceres::TAKE_OWNERSHIP, 4, nd),
                           nullptr, x);
  if (!options.free_c12) problem.SetManifold(x, new ceres::SubsetManifold(4, {2}));
  const ceres::Solver::Summary summary =
      detail::solve_until(problem, options.max_iterations, options.function_tolerance, options.chi2_target);
  fs.converged = summary.termination_type == ceres::CONVERGENCE || summary.termination_type == ceres::USER_SUCCESS;
  fs.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  fs.n_residuals = 4;
  fs.n_parameters = options.free_c12 ? 4 : 3;
  fs.chi2 = 2.0 * summary.final_cost;
  fs.sigma_basis = "weights: the standard errors of the DEM's mean readings over packings; errors of the mean, no chi^2 "
                   "rescaling; the constants' errors exclude that of rho_bulk";
  if (!fs.converged) fs.diagnostics.push_back("orthotropic_continuum: the solver did not converge (" + summary.message + ")");
  if (!summary.IsSolutionUsable()) {
    fs.diagnostics.push_back("orthotropic_continuum: no usable solution; nothing is determined");
    return fit;
  }
  // Standard errors: C = (J^T J)^-1 of the whitened residuals (DENSE_SVD, which also gives the rank).
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> pairs = {{x, x}};
  std::optional<std::array<double, 4>> sx;
  if (covariance.Compute(pairs, &problem)) {
    double c[16];
    covariance.GetCovarianceBlock(x, x, c);
    sx = std::array<double, 4>{};
    for (int k = 0; k < 4; ++k) (*sx)[k] = std::sqrt(std::max(0.0, c[5 * k]));
    fs.rank = fs.n_parameters;
  } else {
    fs.diagnostics.push_back("orthotropic_continuum: ceres::Covariance failed (rank-deficient Jacobian); no standard errors");
  }
  if (!options.free_c12) {
    // C12 = sqrt(x11 x22) C12_ref: its error by propagation, d x12 = (x22 dx11 + x11 dx22) / (2 x12).
    x[2] = std::sqrt(x[0] * x[1]);
    if (sx) {
      double c[16];
      covariance.GetCovarianceBlock(x, x, c);
      const double g0 = x[1] / (2 * x[2]), g1 = x[0] / (2 * x[2]);
      (*sx)[2] = std::sqrt(std::max(0.0, g0 * g0 * c[0] + g1 * g1 * c[5] + 2 * g0 * g1 * c[1]));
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
