#include "calibrate/elastic.h"

#include <cmath>
#include <sstream>

#include <ceres/ceres.h>
#include <Eigen/Dense>

#include "calibrate/csv.h"
#include "calibrate/isotropic_wave_residual.h"
#include "calibrate/solve.h"
#include "calibrate/stats.h"
#include "core/elastic.h"

namespace granlab::calibrate {

using detail::mean;
using detail::sample_cov;
using detail::sample_std;

ElasticData read_elastic_csv(const std::string& path) {
  const std::vector<CsvColumn> columns = {
      {"c_l_m_s", true, 0.0, true, {}, false},
      {"c_s_m_s", true, 0.0, false, {}, false},
      {"rho_bulk_kg_m3", true, 0.0, true, {}, false},
      {"seed", false, {}, false, {}, false, true},
  };
  const CsvTable t = read_csv(path, columns);
  ElasticData data;
  data.path = path;
  data.ignored_columns = t.ignored_columns;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    data.rows.push_back({*t.values[0][r], *t.values[1][r], *t.values[2][r]});
    if (t.values[3][r]) data.seeds.push_back(static_cast<long long>(*t.values[3][r]));
  }
  return data;
}

std::optional<IsotropicConstants> isotropic_from_speeds(const WaveSpeeds& c) {
  if (!elastic::speeds_admissible(c.c_l_m_s, c.c_s_m_s)) return std::nullopt;
  return elastic::isotropic_from_speeds(c.c_l_m_s, c.c_s_m_s);
}

WaveSpeeds speeds_from_isotropic(const IsotropicConstants& k) {
  return {elastic::longitudinal_speed(k.E_over_rho_m2_s2, k.nu), elastic::shear_speed(k.E_over_rho_m2_s2, k.nu)};
}

namespace {

std::string num(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

// Measurement covariance of one row's (c_l, c_s), and how it was obtained.
Eigen::Matrix2d row_covariance(const std::vector<double>& cl, const std::vector<double>& cs,
                               double default_rel, std::string* weights,
                               std::vector<std::string>* diagnostics) {
  const std::size_t n = cl.size();
  const double m[2] = {mean(cl), mean(cs)};
  double sd[2] = {sample_std(cl), sample_std(cs)};
  const char* name[2] = {"c_l", "c_s"};
  bool defaulted = false;
  for (int k = 0; k < 2; ++k) {
    if (n >= 2 && sd[k] > 1e-12 * m[k]) continue;
    sd[k] = default_rel * m[k];
    defaulted = true;
    diagnostics->push_back(
        std::string(name[k]) + ": " +
        (n < 2 ? "one row, no measured spread" : "no scatter across " + std::to_string(n) + " rows") +
        "; its uncertainty is the default " + num(100.0 * default_rel) + " % of the value");
  }
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  S(0, 0) = sd[0] * sd[0];
  S(1, 1) = sd[1] * sd[1];
  *weights = defaulted ? "default_relative" : "sample_std";
  if (!defaulted && n >= 3) {
    const double r = sample_cov(cl, cs) / (sd[0] * sd[1]);
    if (std::abs(r) < 0.999) {
      S(0, 1) = S(1, 0) = r * sd[0] * sd[1];
      *weights = "sample_covariance";
    }
  }
  return S;
}

// The rows' means (density with its error of the mean, speeds, their correlation).
void fill_means(ElasticFit& fit, const std::vector<WaveMeasurement>& rows, std::vector<double>& cl,
                std::vector<double>& cs) {
  std::vector<double> rho;
  for (const auto& r : rows) {
    cl.push_back(r.c_l_m_s);
    cs.push_back(r.c_s_m_s);
    rho.push_back(r.rho_bulk_kg_m3);
  }
  const double n = static_cast<double>(rows.size());
  fit.rho_bulk_kg_m3.value = mean(rho);
  if (rows.size() >= 2) fit.rho_bulk_kg_m3.sigma = sample_std(rho) / std::sqrt(n);
  fit.c_l_m_s.value = mean(cl);
  fit.c_s_m_s.value = mean(cs);
  if (rows.size() >= 3 && sample_std(cl) > 0.0 && sample_std(cs) > 0.0)
    fit.speed_correlation = sample_cov(cl, cs) / (sample_std(cl) * sample_std(cs));
}

// E = (E/rho) rho_bulk, its error from both factors' errors of the mean.
void fill_modulus(ElasticFit& fit) {
  if (!fit.E_over_rho_m2_s2) return;
  const double er = fit.E_over_rho_m2_s2->value, rm = fit.rho_bulk_kg_m3.value;
  fit.E_Pa = Estimate{er * rm, std::nullopt};
  if (fit.E_over_rho_m2_s2->sigma) {
    const double a = rm * *fit.E_over_rho_m2_s2->sigma;
    const double b = er * fit.rho_bulk_kg_m3.sigma.value_or(0.0);
    fit.E_Pa->sigma = std::sqrt(a * a + b * b);
  }
}

}  // namespace

ElasticFit fit_elastic(const std::vector<WaveMeasurement>& rows, const ElasticOptions& options) {
  ElasticFit fit;
  FitSummary& fs = fit.summary;
  fit.n_rows = static_cast<int>(rows.size());
  if (rows.empty()) {
    fs.diagnostics.push_back("elastic: no rows; nothing is determined");
    return fit;
  }
  std::vector<double> cl, cs;
  fill_means(fit, rows, cl, cs);
  const double n = static_cast<double>(rows.size());

  // Data that no isotropic solid fits: say so and determine nothing but the density.
  if (!(fit.c_s_m_s.value > 0.0)) {
    fs.diagnostics.push_back(
        "elastic: c_s is zero in every row: no shear stiffness (the limit nu -> 1/2, E -> 0 of a "
        "fluid); nu, E/rho and E are not determined");
    fs.sigma_basis = "none";
    fit.weights = "none";
    return fit;
  }
  if (!isotropic_from_speeds({fit.c_l_m_s.value, fit.c_s_m_s.value})) {
    fs.diagnostics.push_back("elastic: mean c_l / c_s = " + num(fit.c_l_m_s.value / fit.c_s_m_s.value) +
                             " is not above 2/sqrt(3) = 1.1547: no isotropic solid with nu > -1 "
                             "has these speeds; nu, E/rho and E are not determined");
    fs.sigma_basis = "none";
    fit.weights = "none";
    return fit;
  }

  const Eigen::Matrix2d Sigma =
      row_covariance(cl, cs, options.default_relative_sigma, &fit.weights, &fs.diagnostics);
  fit.c_l_m_s.sigma = std::sqrt(Sigma(0, 0) / n);
  fit.c_s_m_s.sigma = std::sqrt(Sigma(1, 1) / n);
  // S = L^-1 with Sigma = L L^T, so that S^T S = Sigma^-1.
  const Eigen::Matrix2d L = Sigma.llt().matrixL();
  const Eigen::Matrix2d S = L.inverse();

  // A deliberately generic start (the solver, not Eqs. 2-3, finds the answer).
  const double E_over_rho_ref = fit.c_s_m_s.value * fit.c_s_m_s.value;
  double nu = 0.25;
  double x = 2.5;
  ceres::Problem problem;
  for (const auto& r : rows) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<IsotropicWaveResidual, 2, 1, 1>(
            new IsotropicWaveResidual(r.c_l_m_s, r.c_s_m_s, S, E_over_rho_ref)),
        nullptr, &nu, &x);
  }
  problem.SetParameterLowerBound(&nu, 0, -1.0 + 1e-9);
  problem.SetParameterUpperBound(&nu, 0, 0.5 - 1e-9);
  problem.SetParameterLowerBound(&x, 0, 1e-12);
  const detail::Solved solved = detail::solve(problem, {&nu, &x}, {"nu", "E/rho"},
                                              detail::SigmaScale::kFromWeights, "elastic");
  const std::vector<std::string> notes = fs.diagnostics;
  fs = solved.summary;
  fs.diagnostics.insert(fs.diagnostics.begin(), notes.begin(), notes.end());
  fs.sigma_basis = "weights from the measured spread (" + fit.weights +
                   "), errors of the mean, no chi^2 rescaling; E adds the error of the mean "
                   "rho_bulk" + (rows.size() < 2 ? " (zero: one row)" : "");

  auto take = [&](int j, double value, double scale) {
    std::optional<Estimate> e;
    if (!solved.determined[j]) return e;
    e = Estimate{value, std::nullopt};
    if (solved.sigma[j] >= 0.0) e->sigma = solved.sigma[j] * scale;
    return e;
  };
  fit.nu = take(0, nu, 1.0);
  fit.E_over_rho_m2_s2 = take(1, x * E_over_rho_ref, E_over_rho_ref);
  fill_modulus(fit);
  return fit;
}

}  // namespace granlab::calibrate
