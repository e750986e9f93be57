#include "calibrate/lattice.h"

#include <cmath>

#include <ceres/ceres.h>

#include "calibrate/csv.h"
#include "calibrate/lateral_stress_residual.h"
#include "calibrate/lattice_speed_residual.h"
#include "calibrate/solve.h"
#include "calibrate/stats.h"
#include "core/errors.h"

namespace granlab::calibrate {

using detail::mean;
using detail::sample_std;

LatticeData read_lattice_csv(const std::string& path) {
  const std::vector<CsvColumn> columns = {
      {"c_lx_m_s", true, 0.0, true, {}, false},
      {"c_ly_m_s", true, 0.0, true, {}, false},
      {"c_s_m_s", true, 0.0, false, {}, false},
      {"rho_bulk_kg_m3", true, 0.0, true, {}, false},
      {"strain_yy", false, {}, false, {}, false},
      {"stress_xx_Pa", false, {}, false, {}, false},
      {"seed", false, {}, false, {}, false, true},
  };
  const CsvTable t = read_csv(path, columns);
  if (t.present[4] != t.present[5])
    throw InputError(path + ": the columns strain_yy and stress_xx_Pa go together; the header has only '" +
                     std::string(t.present[4] ? "strain_yy" : "stress_xx_Pa") + "'");
  LatticeData data;
  data.path = path;
  data.ignored_columns = t.ignored_columns;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    LatticeMeasurement m{*t.values[0][r], *t.values[1][r], *t.values[2][r], *t.values[3][r],
                         t.values[4][r], t.values[5][r]};
    if (m.strain_yy.has_value() != m.stress_xx_Pa.has_value())
      throw InputError(path + ":" + std::to_string(t.line[r]) +
                       ": strain_yy and stress_xx_Pa must both be given or both be empty");
    if (m.strain_yy && *m.strain_yy == 0.0)
      throw InputError(path + ":" + std::to_string(t.line[r]) +
                       ": column 'strain_yy': 0 is not allowed (a uniaxial-strain test needs a "
                       "nonzero strain)");
    data.rows.push_back(m);
    if (t.values[6][r]) data.seeds.push_back(static_cast<long long>(*t.values[6][r]));
  }
  return data;
}

PlaneStiffness square_lattice_long_wave(const SquareLattice& l) {
  const double lever = 2.0 * l.radius_m;
  PlaneStiffness C;
  C.C11_Pa = l.k_n_Pa;
  C.C22_Pa = l.k_n_Pa;
  C.C12_Pa = 0.0;
  C.C66_Pa = l.k_s_Pa * lever * lever / (2.0 * l.spacing_m * l.spacing_m);
  return C;
}

PlaneStiffness hexagonal_lattice_long_wave(const SquareLattice& l) {
  const double lever = 2.0 * l.radius_m;
  const double ks = l.k_s_Pa * lever * lever / (l.spacing_m * l.spacing_m);
  const double q = std::sqrt(3.0) / 4.0;
  PlaneStiffness C;
  C.C11_Pa = q * (3.0 * l.k_n_Pa + ks);
  C.C22_Pa = C.C11_Pa;
  C.C12_Pa = q * (l.k_n_Pa - ks);
  C.C66_Pa = q * (l.k_n_Pa + ks);
  return C;
}

double square_lattice_density(const SquareLattice& l, double rho_particle_kg_m3) {
  const double pi = 3.14159265358979323846;
  return rho_particle_kg_m3 * pi * l.radius_m * l.radius_m / (l.spacing_m * l.spacing_m);
}

namespace {

void append(std::vector<std::string>* to, const std::vector<std::string>& from) {
  to->insert(to->end(), from.begin(), from.end());
}

std::optional<Estimate> take(const detail::Solved& s, int j, double value, double scale) {
  if (!s.determined[j]) return std::nullopt;
  Estimate e{value, std::nullopt};
  if (s.sigma[j] >= 0.0) e.sigma = s.sigma[j] * scale;
  return e;
}

// Step 1: C11, C22, C66 from the speeds, each weighted by its measured spread.
void fit_speed_moduli(LatticeFit& fit, const std::vector<LatticeMeasurement>& rows, const LatticeOptions& options) {
  struct Speed {
    const char* column;
    const char* modulus;
    double LatticeMeasurement::*c;
  };
  const Speed speeds[3] = {{"c_lx", "C11", &LatticeMeasurement::c_lx_m_s},
                           {"c_ly", "C22", &LatticeMeasurement::c_ly_m_s},
                           {"c_s", "C66", &LatticeMeasurement::c_s_m_s}};
  std::vector<std::string> notes;
  double x[3] = {1.0, 1.0, 1.0};
  double C_ref[3] = {0.0, 0.0, 0.0};
  std::vector<double*> blocks;
  std::vector<std::string> names;
  std::vector<int> which;
  ceres::Problem problem;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c;
    for (const auto& r : rows) c.push_back(r.*(speeds[k].c));
    const double cm = mean(c);
    if (!(cm > 0.0)) {
      notes.push_back(std::string("lattice: ") + speeds[k].column +
                      " is zero in every row (a mechanism, no stiffness in that mode); " +
                      speeds[k].modulus + " is not determined");
      continue;
    }
    double sigma_c = sample_std(c);
    if (rows.size() < 2 || !(sigma_c > 1e-12 * cm)) {
      sigma_c = options.default_relative_sigma * cm;
      notes.push_back(std::string(speeds[k].column) + ": " +
                      (rows.size() < 2 ? "one row, no measured spread"
                                       : "no scatter across " + std::to_string(rows.size()) + " rows") +
                      "; its uncertainty is the default " +
                      std::to_string(100.0 * options.default_relative_sigma).substr(0, 4) +
                      " % of the value");
    }
    C_ref[k] = fit.rho_bulk_kg_m3.value * cm * cm;
    x[k] = 0.8;  // a generic start, away from the answer
    for (const auto& r : rows)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LatticeSpeedResidual, 1, 1>(
                                   new LatticeSpeedResidual(r.*(speeds[k].c), r.rho_bulk_kg_m3,
                                                            sigma_c, C_ref[k])),
                               nullptr, &x[k]);
    problem.SetParameterLowerBound(&x[k], 0, 1e-12);
    blocks.push_back(&x[k]);
    names.push_back(speeds[k].modulus);
    which.push_back(k);
  }
  if (!blocks.empty()) {
    const detail::Solved s =
        detail::solve(problem, blocks, names, detail::SigmaScale::kFromWeights, "lattice speeds");
    fit.summary = s.summary;
    fit.summary.sigma_basis =
        "C11, C22, C66: weights from each speed's measured spread (or the default relative "
        "uncertainty), no chi^2 rescaling; C12: uniform weights, reduced chi^2";
    for (std::size_t j = 0; j < blocks.size(); ++j) {
      const int k = which[j];
      std::optional<Estimate> e = take(s, static_cast<int>(j), x[k] * C_ref[k], C_ref[k]);
      (k == 0 ? fit.C11_Pa : k == 1 ? fit.C22_Pa : fit.C66_Pa) = e;
    }
  }
  fit.summary.diagnostics.insert(fit.summary.diagnostics.begin(), notes.begin(), notes.end());
}

// Step 2: C12 from the quasi-static tests, if any (wave speeds along the axes do not see it).
void fit_lateral_modulus(LatticeFit& fit, const std::vector<LatticeMeasurement>& rows) {
  std::vector<const LatticeMeasurement*> tests;
  for (const auto& r : rows)
    if (r.strain_yy) tests.push_back(&r);
  fit.n_static_tests = static_cast<int>(tests.size());
  if (tests.empty()) {
    fit.summary.diagnostics.push_back(
        "lattice: no quasi-static uniaxial-strain test (strain_yy, stress_xx_Pa): C12 is not "
        "determined by wave speeds along the axes and is left out");
    return;
  }
  double eps2 = 0.0;
  for (const auto* t : tests) eps2 += *t->strain_yy * *t->strain_yy;
  const double eps_scale = std::sqrt(eps2 / tests.size());
  const double C12_ref = fit.C22_Pa ? fit.C22_Pa->value : fit.rho_bulk_kg_m3.value * rows[0].c_ly_m_s *
                                                               rows[0].c_ly_m_s;
  double x12 = 0.1;
  ceres::Problem p12;
  for (const auto* t : tests)
    p12.AddResidualBlock(new ceres::AutoDiffCostFunction<LateralStressResidual, 1, 1>(
                             new LateralStressResidual(*t->strain_yy, *t->stress_xx_Pa, C12_ref,
                                                       eps_scale)),
                         nullptr, &x12);
  const detail::Solved s12 =
      detail::solve(p12, {&x12}, {"C12"}, detail::SigmaScale::kReducedChi2, "lattice C12");
  append(&fit.summary.diagnostics, s12.summary.diagnostics);
  fit.C12_Pa = take(s12, 0, x12 * C12_ref, C12_ref);
}

}  // namespace

LatticeFit fit_lattice(const std::vector<LatticeMeasurement>& rows, const LatticeOptions& options) {
  LatticeFit fit;
  fit.n_rows = static_cast<int>(rows.size());
  if (rows.empty()) {
    fit.summary.diagnostics.push_back("lattice: no rows; nothing is determined");
    return fit;
  }
  std::vector<double> rho;
  for (const auto& r : rows) rho.push_back(r.rho_bulk_kg_m3);
  fit.rho_bulk_kg_m3.value = mean(rho);
  if (rows.size() >= 2) fit.rho_bulk_kg_m3.sigma = sample_std(rho) / std::sqrt(rho.size());

  fit_speed_moduli(fit, rows, options);
  fit_lateral_modulus(fit, rows);
  return fit;
}

}  // namespace granlab::calibrate
