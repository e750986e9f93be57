// Isotropic elastic constants of a random packing from its measured wave speeds.
//
// The paper's Eqs. 2-3 (isotropic; read as plane strain, where they hold unchanged):
//
//     nu    = (c_l^2 - 2 c_s^2) / (2 (c_l^2 - c_s^2))
//     E/rho = c_s^2 (2 + (c_l^2 - 2 c_s^2) / (c_l^2 - c_s^2)) = 2 c_s^2 (1 + nu)
//
// They need c_l / c_s > 2 / sqrt(3) (nu > -1); c_l / c_s -> infinity is nu -> 1/2.
//
// The fit: nu and E/rho by least squares on every row's (c_l, c_s), residuals whitened by the
// measured spread across rows (isotropic_wave_residual.h). Since the model reaches any
// admissible pair of speeds, the estimate equals Eqs. 2-3 applied to the mean speeds; the fit
// is there for the standard errors, which are the errors of the mean propagated through the
// model by ceres::Covariance (DENSE_SVD), *not* rescaled by chi^2 (the weights already are the
// data's spread). The weights (`weights` in the result):
//   - "sample_covariance": 3 or more rows: the 2 x 2 sample covariance of (c_l, c_s), so a
//     correlation between the speeds of one packing is accounted for;
//   - "sample_std": 2 rows, or speeds correlated so strongly (|r| > 0.999) that the covariance
//     is singular: each speed's sample standard deviation, correlation ignored;
//   - "default_relative": one row, or a speed without scatter: a stated relative uncertainty
//     (ElasticOptions::default_relative_sigma, 1 %) of that speed; a diagnostic says so.
// E = (E/rho) * mean(rho_bulk), its error adding in quadrature the error of the mean of
// rho_bulk (zero with one row; said in `sigma_basis`).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "calibrate/estimate.h"
#include "core/elastic.h"

namespace granlab::calibrate {

// One packing (or seed): physical wave speeds (not the paper's 2L/T convention) and its bulk
// (area-based) density.
struct WaveMeasurement {
  double c_l_m_s = 0.0;
  double c_s_m_s = 0.0;
  double rho_bulk_kg_m3 = 0.0;
};

struct ElasticData {
  std::string path;
  std::vector<WaveMeasurement> rows;
  std::vector<long long> seeds;              // from an optional `seed` column
  std::vector<std::string> ignored_columns;
};

// CSV with header `c_l_m_s,c_s_m_s,rho_bulk_kg_m3` (any order; optional `seed`). c_l > 0,
// c_s >= 0, rho_bulk > 0. Throws InputError naming the line and column.
ElasticData read_elastic_csv(const std::string& path);

using IsotropicConstants = elastic::IsotropicConstants;
struct WaveSpeeds {
  double c_l_m_s = 0.0;
  double c_s_m_s = 0.0;
};

// Eqs. 2-3; std::nullopt when c_s <= 0 or c_l / c_s <= 2 / sqrt(3).
std::optional<IsotropicConstants> isotropic_from_speeds(const WaveSpeeds& c);
// Their inverse (isotropic_wave_residual.h). Requires -1 < nu < 1/2, E/rho > 0.
WaveSpeeds speeds_from_isotropic(const IsotropicConstants& k);

struct ElasticOptions {
  double default_relative_sigma = 0.01;
};

struct ElasticFit {
  int n_rows = 0;
  std::optional<Estimate> nu;                 // absent when the data do not determine it
  std::optional<Estimate> E_over_rho_m2_s2;
  std::optional<Estimate> E_Pa;
  Estimate rho_bulk_kg_m3;                     // mean, sigma = error of the mean (rows >= 2)
  Estimate c_l_m_s;                            // means of the rows, with errors of the mean
  Estimate c_s_m_s;
  std::optional<double> speed_correlation;     // sample correlation of c_l and c_s (rows >= 3)
  std::string weights = "none";                // see above
  FitSummary summary;                          // sigma_basis, diagnostics
};

ElasticFit fit_elastic(const std::vector<WaveMeasurement>& rows, const ElasticOptions& options = {});

}  // namespace granlab::calibrate
