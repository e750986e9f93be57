#include "calibrate/griffith.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <ceres/ceres.h>

#include "calibrate/csv.h"
#include "calibrate/griffith_residual.h"
#include "calibrate/power_law_residual.h"
#include "calibrate/solve.h"
#include "core/errors.h"

namespace granlab::calibrate {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace

double feddersen_factor(double a, std::optional<double> W) {
  if (!W) return 1.0;
  return std::sqrt(1.0 / std::cos(kPi * a / *W));
}

double griffith_strength(double K, double a0, double a, std::optional<double> W) {
  return K / (feddersen_factor(a, W) * std::sqrt(kPi * (a + a0)));
}

double point_stress_strength(double C, double r, double a, std::optional<double> W) {
  return C * std::sqrt(2.0 * a * r + r * r) / ((a + r) * feddersen_factor(a, W));
}

GriffithData read_griffith_csv(const std::string& path, std::optional<double> width_m) {
  const std::vector<CsvColumn> columns = {
      {"half_length_m", true, 0.0, false, {}, false},
      {"strength_Pa", true, 0.0, true, {}, false},
      {"width_m", false, 0.0, true, {}, false},
      {"seed", false, {}, false, {}, false, true},
  };
  const CsvTable t = read_csv(path, columns);
  if (width_m && t.present[2])
    throw InputError(path + ": the file has a width_m column and --width-m was given; use one");
  if (width_m && !(*width_m > 0.0))
    throw InputError("--width-m: " + num(*width_m) + " is out of range; allowed: > 0");
  GriffithData data;
  data.path = path;
  data.ignored_columns = t.ignored_columns;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    CrackStrength c{*t.values[0][r], *t.values[1][r], width_m ? width_m : t.values[2][r]};
    if (c.width_m && !(2.0 * c.half_length_m < *c.width_m))
      throw InputError(path + ":" + std::to_string(t.line[r]) + ": half_length_m " +
                       num(c.half_length_m) + " with width " + num(*c.width_m) +
                       " m: the crack must be shorter than the strip, 2 a < W");
    data.rows.push_back(c);
    if (t.values[3][r]) data.seeds.push_back(static_cast<long long>(*t.values[3][r]));
  }
  return data;
}

namespace {

ceres::LossFunction* make_loss(const GriffithOptions& o) {
  switch (o.loss) {
    case RobustLoss::kHuber: return new ceres::HuberLoss(o.loss_scale);
    case RobustLoss::kCauchy: return new ceres::CauchyLoss(o.loss_scale);
    case RobustLoss::kNone: break;
  }
  return nullptr;
}

std::optional<Estimate> take(const detail::Solved& s, int j, double value, double dvalue) {
  if (!s.determined[j]) return std::nullopt;
  Estimate e{value, std::nullopt};
  if (s.sigma[j] >= 0.0) e.sigma = s.sigma[j] * std::abs(dvalue);
  return e;
}

struct Point {
  double a, log_sigma, log_F;
  std::optional<double> W;
  double strength;
};

double rms_log(ceres::Problem& problem) {
  double cost = 0.0;
  ceres::Problem::EvaluateOptions eval;
  eval.apply_loss_function = false;
  problem.Evaluate(eval, &cost, nullptr, nullptr, nullptr);
  return std::sqrt(2.0 * cost / problem.NumResiduals());
}

void flag_poor(StrengthLawFit* fit, const char* name, const std::optional<Estimate>& e) {
  if (e && e->sigma && *e->sigma > std::abs(e->value))
    fit->summary.diagnostics.push_back(fit->model + ": " + name + " is poorly determined (sigma " +
                                       num(*e->sigma) + " > |value| " + num(std::abs(e->value)) + ")");
}

// griffith (with_a0) and griffith_pure.
StrengthLawFit fit_griffith_law(const std::vector<Point>& pts, bool with_a0, double a_ref,
                                double a_min, const GriffithOptions& o) {
  StrengthLawFit fit;
  fit.model = with_a0 ? "griffith" : "griffith_pure";
  fit.n_points = static_cast<int>(pts.size());
  if (pts.empty()) {
    fit.summary.diagnostics.push_back(fit.model + ": no usable points");
    return fit;
  }
  // z = a0 / a_ref; a0 > -a_min (a small margin keeps log(a + a0) finite).
  const double z_lo = (-a_min + 1e-9 * a_ref) / a_ref;
  double z = std::max(0.0, z_lo + 0.1);
  if (a_min > 0.0) z = 0.0;
  double log_K = 0.0;
  for (const auto& p : pts) log_K += p.log_sigma + p.log_F + 0.5 * std::log(kPi * (p.a + z * a_ref));
  log_K = log_K / pts.size() + 0.3;  // start a little off
  ceres::Problem problem;
  for (const auto& p : pts) {
    if (with_a0)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<GriffithResidual, 1, 1, 1>(
                                   new GriffithResidual(p.a, p.strength, p.log_F, a_ref)),
                               make_loss(o), &log_K, &z);
    else
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PureGriffithResidual, 1, 1>(
                                   new PureGriffithResidual(p.a, p.strength, p.log_F)),
                               make_loss(o), &log_K);
  }
  std::vector<double*> blocks = {&log_K};
  std::vector<std::string> names = {"K_Ic"};
  if (with_a0) {
    problem.SetParameterLowerBound(&z, 0, z_lo);
    blocks.push_back(&z);
    names.push_back("a0");
  }
  const detail::Solved s =
      detail::solve(problem, blocks, names, detail::SigmaScale::kReducedChi2, fit.model);
  fit.summary = s.summary;
  fit.summary.sigma_basis = "ceres::Covariance (DENSE_SVD) scaled by the reduced chi^2 of the log residuals";
  const double K = std::exp(log_K);
  fit.K_Ic_Pa_sqrt_m = take(s, 0, K, K);
  if (with_a0) fit.a0_m = take(s, 1, z * a_ref, a_ref);
  fit.rms_log_residual = rms_log(problem);
  flag_poor(&fit, "K_Ic", fit.K_Ic_Pa_sqrt_m);
  flag_poor(&fit, "a0", fit.a0_m);
  return fit;
}

// power (a0 = 0) and power_a0.
StrengthLawFit fit_power_law(const std::vector<Point>& pts, bool with_a0, double a_ref, double a_min,
                             const GriffithOptions& o, const StrengthLawFit* start) {
  StrengthLawFit fit;
  fit.model = with_a0 ? "power_a0" : "power";
  fit.n_points = static_cast<int>(pts.size());
  if (pts.empty()) {
    fit.summary.diagnostics.push_back(fit.model + ": no usable points");
    return fit;
  }
  const double z_lo = (-a_min + 1e-9 * a_ref) / a_ref;
  double z = a_min > 0.0 ? 0.0 : z_lo + 0.1;
  double m = 0.4;
  double log_A = 0.0;
  if (start && start->A && start->m) {
    m = start->m->value;
    log_A = std::log(start->A->value);
  } else {
    for (const auto& p : pts) log_A += p.log_sigma + p.log_F + m * std::log(p.a + z * a_ref);
    log_A /= pts.size();
  }
  ceres::Problem problem;
  for (const auto& p : pts) {
    if (with_a0)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PowerLawA0Residual, 1, 1, 1, 1>(
                                   new PowerLawA0Residual(p.a, p.strength, p.log_F, a_ref)),
                               make_loss(o), &log_A, &m, &z);
    else
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PowerLawResidual, 1, 1, 1>(
                                   new PowerLawResidual(p.a, p.strength, p.log_F)),
                               make_loss(o), &log_A, &m);
  }
  std::vector<double*> blocks = {&log_A, &m};
  std::vector<std::string> names = {"A", "m"};
  if (with_a0) {
    problem.SetParameterLowerBound(&z, 0, z_lo);
    blocks.push_back(&z);
    names.push_back("a0");
  }
  const detail::Solved s =
      detail::solve(problem, blocks, names, detail::SigmaScale::kReducedChi2, fit.model);
  fit.summary = s.summary;
  fit.summary.sigma_basis = "ceres::Covariance (DENSE_SVD) scaled by the reduced chi^2 of the log residuals";
  const double A = std::exp(log_A);
  fit.A = take(s, 0, A, A);
  fit.m = take(s, 1, m, 1.0);
  if (with_a0) fit.a0_m = take(s, 2, z * a_ref, a_ref);
  fit.rms_log_residual = rms_log(problem);
  flag_poor(&fit, "m", fit.m);
  flag_poor(&fit, "a0", fit.a0_m);
  return fit;
}

// point_stress: (log C, z = r / a_ref), r > 0; cracked rows only (an intact row has no tip).
StrengthLawFit fit_point_stress(const std::vector<Point>& pts, double a_ref, const GriffithOptions& o) {
  StrengthLawFit fit;
  fit.model = "point_stress";
  fit.n_points = static_cast<int>(pts.size());
  if (pts.size() < 3) {
    fit.summary.diagnostics.push_back(fit.model + ": needs at least 3 crack lengths");
    return fit;
  }
  double z = 0.2, log_C = 0.0;
  for (const auto& p : pts) log_C += p.log_sigma + p.log_F + std::log(p.a + z * a_ref) - 0.5 * std::log(2 * p.a * z * a_ref + z * z * a_ref * a_ref);
  log_C /= double(pts.size());
  ceres::Problem problem;
  for (const auto& p : pts)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointStressResidual, 1, 1, 1>(
                                 new PointStressResidual(p.a, p.strength, p.log_F, a_ref)),
                             make_loss(o), &log_C, &z);
  problem.SetParameterLowerBound(&z, 0, 1e-6);
  const detail::Solved s =
      detail::solve(problem, {&log_C, &z}, {"C", "r"}, detail::SigmaScale::kReducedChi2, fit.model);
  fit.summary = s.summary;
  fit.summary.sigma_basis = "ceres::Covariance (DENSE_SVD) scaled by the reduced chi^2 of the log residuals";
  const double C = std::exp(log_C);
  fit.C_Pa = take(s, 0, C, C);
  fit.r_m = take(s, 1, z * a_ref, a_ref);
  fit.rms_log_residual = rms_log(problem);
  flag_poor(&fit, "r", fit.r_m);
  return fit;
}

std::optional<GriffithRegime> find_regime(std::vector<Point> pts, const GriffithOptions& o) {
  std::sort(pts.begin(), pts.end(), [](const Point& x, const Point& y) { return x.a < y.a; });
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (k > 0 && pts[k].a == pts[k - 1].a) continue;  // a tail starts at a distinct length
    const std::size_t n = pts.size() - k;
    if (static_cast<int>(n) < o.regime_min_points) break;
    // Log-space least squares for K alone: log K = mean(log sigma + log F + 0.5 log(pi a)).
    double log_K = 0.0;
    for (std::size_t i = k; i < pts.size(); ++i)
      log_K += pts[i].log_sigma + pts[i].log_F + 0.5 * std::log(kPi * pts[i].a);
    const double K = std::exp(log_K / n);
    double worst = 0.0;
    for (std::size_t i = k; i < pts.size(); ++i)
      worst = std::max(worst, std::abs(griffith_strength(K, 0.0, pts[i].a, pts[i].W) /
                                           pts[i].strength - 1.0));
    if (worst <= o.regime_tolerance) return GriffithRegime{pts[k].a, K, static_cast<int>(n), worst};
  }
  return std::nullopt;
}

}  // namespace

GriffithFit fit_griffith(const std::vector<CrackStrength>& rows, const GriffithOptions& o) {
  GriffithFit fit;
  fit.n_rows = static_cast<int>(rows.size());
  std::vector<Point> all, cracked;
  std::vector<double> lengths;
  for (const auto& r : rows) {
    const Point p{r.half_length_m, std::log(r.strength_Pa), std::log(feddersen_factor(r.half_length_m, r.width_m)),
                  r.width_m, r.strength_Pa};
    if (r.width_m) fit.finite_width = true;
    all.push_back(p);
    if (r.half_length_m > 0.0) {
      cracked.push_back(p);
      lengths.push_back(r.half_length_m);
    }
  }
  if (rows.empty()) {
    fit.diagnostics.push_back("griffith: no rows; nothing is determined");
    return fit;
  }
  if (cracked.size() < all.size())
    fit.diagnostics.push_back(std::to_string(all.size() - cracked.size()) +
                              " row(s) with half_length_m = 0 (intact) enter only the fits with a0");
  // A length scale of the data for a0's parameterisation: the median crack half-length.
  double a_ref = 1.0;
  if (!lengths.empty()) {
    std::sort(lengths.begin(), lengths.end());
    a_ref = lengths[lengths.size() / 2];
  }
  double a_min = all[0].a;
  for (const auto& p : all) a_min = std::min(a_min, p.a);
  double a_min_cracked = lengths.empty() ? 0.0 : lengths.front();

  fit.griffith = fit_griffith_law(all, true, a_ref, a_min, o);
  fit.griffith_pure = fit_griffith_law(cracked, false, a_ref, a_min_cracked, o);
  fit.power = fit_power_law(cracked, false, a_ref, a_min_cracked, o, nullptr);
  fit.power_a0 = fit_power_law(all, true, a_ref, a_min, o, &fit.power);
  fit.point_stress = fit_point_stress(cracked, a_ref, o);
  fit.regime = find_regime(cracked, o);
  if (!fit.regime)
    fit.diagnostics.push_back("griffith regime: no tail of at least " +
                              std::to_string(o.regime_min_points) +
                              " crack lengths that the pure law (K_Ic refitted) predicts within " +
                              num(100.0 * o.regime_tolerance) + " %");
  return fit;
}

}  // namespace granlab::calibrate
