#include "calibrate/solve.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace granlab::calibrate::detail {
namespace {

// Ceres's threshold for a rank-deficient Jacobian (covariance.h): sigma_min / sigma_max below
// sqrt(min_reciprocal_condition_number) = sqrt(1e-14).
constexpr double kRankTolerance = 1e-7;

bool at_bound(ceres::Problem& problem, double* block) {
  const double v = *block;
  const double lo = problem.GetParameterLowerBound(block, 0);
  const double hi = problem.GetParameterUpperBound(block, 0);
  const double tol = 1e-9 * std::max(1.0, std::abs(v));
  return (std::isfinite(lo) && v - lo < tol) || (std::isfinite(hi) && hi - v < tol);
}

}  // namespace

namespace {

// Levenberg-Marquardt to tight tolerances. Those can end, at the minimum, in "invalid steps"
// (no model decrease left): then one polish from there with Ceres's default tolerances.
ceres::Solver::Summary solve_tight(ceres::Problem& problem) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable() && std::isfinite(summary.final_cost)) {
    const ceres::Solver::Options defaults;
    options.function_tolerance = defaults.function_tolerance;
    options.gradient_tolerance = defaults.gradient_tolerance;
    options.parameter_tolerance = defaults.parameter_tolerance;
    ceres::Solve(options, &problem, &summary);
  }
  return summary;
}

// The weighted (and robustified) Jacobian at the solution: its singular values give the rank,
// its right null space the undetermined parameters (out.determined). False when it is not
// finite.
bool rank_of_jacobian(ceres::Problem& problem, const std::vector<double*>& blocks,
                      const std::vector<std::string>& names, const std::string& what, Solved& out) {
  FitSummary& fs = out.summary;
  const int p = static_cast<int>(blocks.size());
  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = blocks;
  eval.apply_loss_function = true;
  ceres::CRSMatrix crs;
  double cost = 0.0;
  problem.Evaluate(eval, &cost, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
  if (!J.allFinite()) {
    fs.diagnostics.push_back(what + ": the Jacobian is not finite at the solution; nothing is determined");
    return false;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double sv_max = sv.size() > 0 ? sv(0) : 0.0;
  int rank = 0;
  for (int i = 0; i < sv.size(); ++i)
    if (sv_max > 0.0 && sv(i) > kRankTolerance * sv_max) ++rank;
  fs.rank = rank;
  const Eigen::MatrixXd null_space = svd.matrixV().rightCols(p - rank);
  std::string undetermined;
  for (int j = 0; j < p; ++j) {
    out.determined[j] = null_space.cols() == 0 || null_space.row(j).norm() < 1e-3;
    if (!out.determined[j]) undetermined += (undetermined.empty() ? "" : ", ") + names[j];
  }
  if (rank < p)
    fs.diagnostics.push_back(what + ": rank-deficient fit (rank " + std::to_string(rank) + " of " +
                             std::to_string(p) + " with " + std::to_string(fs.n_residuals) +
                             " residuals); not determined: " + undetermined);
  return true;
}

// The determined blocks' standard errors from the pseudo-inverse, scaled by `factor`.
void standard_errors(ceres::Problem& problem, const std::vector<double*>& blocks, const std::vector<std::string>& names,
                     double factor, const std::string& what, Solved& out) {
  FitSummary& fs = out.summary;
  const int p = static_cast<int>(blocks.size());
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = p - fs.rank;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (double* b : blocks) pairs.emplace_back(b, b);
  if (!covariance.Compute(pairs, &problem)) {
    fs.diagnostics.push_back(what + ": ceres::Covariance failed; no standard errors");
    return;
  }
  for (int j = 0; j < p; ++j) {
    if (!out.determined[j]) continue;
    if (at_bound(problem, blocks[j])) {
      fs.diagnostics.push_back(what + ": " + names[j] + " ended on its bound; its standard error is not meaningful");
      continue;
    }
    double c = 0.0;
    covariance.GetCovarianceBlock(blocks[j], blocks[j], &c);
    out.sigma[j] = std::sqrt(std::max(0.0, c * factor));
  }
}

}  // namespace

Solved solve(ceres::Problem& problem, const std::vector<double*>& blocks,
             const std::vector<std::string>& names, SigmaScale scale, const std::string& what) {
  Solved out;
  FitSummary& fs = out.summary;
  const int p = static_cast<int>(blocks.size());
  out.determined.assign(blocks.size(), false);
  out.sigma.assign(blocks.size(), -1.0);
  const ceres::Solver::Summary summary = solve_tight(problem);
  fs.converged = summary.termination_type == ceres::CONVERGENCE;
  fs.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  fs.n_residuals = problem.NumResiduals();
  fs.n_parameters = p;
  fs.chi2 = 2.0 * summary.final_cost;
  if (!fs.converged)
    fs.diagnostics.push_back(what + ": the solver did not converge (" + summary.message + ")");
  if (!summary.IsSolutionUsable()) {
    fs.diagnostics.push_back(what + ": no usable solution; nothing is determined");
    return out;
  }
  if (!rank_of_jacobian(problem, blocks, names, what, out)) return out;
  const int rank = fs.rank;
  const int dof = fs.n_residuals - rank;
  if (dof > 0) fs.reduced_chi2 = fs.chi2 / dof;
  double factor = 1.0;
  if (scale == SigmaScale::kReducedChi2) {
    if (!fs.reduced_chi2) {
      fs.diagnostics.push_back(what + ": no degrees of freedom left (" + std::to_string(fs.n_residuals) +
                               " residuals, " + std::to_string(rank) + " parameters): no standard errors");
      return out;
    }
    factor = *fs.reduced_chi2;
  }
  if (rank > 0) standard_errors(problem, blocks, names, factor, what, out);
  return out;
}

ceres::Solver::Summary solve_until(ceres::Problem& problem, int max_iterations, double function_tolerance,
                                   double chi2_target) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.function_tolerance = function_tolerance;
  so.parameter_tolerance = 1e-8;
  so.logging_type = ceres::SILENT;
  struct StopAtTarget : ceres::IterationCallback {
    double target;
    explicit StopAtTarget(double t) : target(t) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
      return 2.0 * it.cost < target ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
    }
  } stop(chi2_target);
  so.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  return summary;
}

ThroughSimulation solve_through_simulation(ceres::Problem& problem, const std::vector<std::pair<double*, int>>& blocks,
                                           int n_parameters, const Until& until, const std::string& what,
                                           FitSummary& fs) {
  ThroughSimulation out;
  const ceres::Solver::Summary summary =
      solve_until(problem, until.max_iterations, until.function_tolerance, until.chi2_target);
  fs.converged = summary.termination_type == ceres::CONVERGENCE || summary.termination_type == ceres::USER_SUCCESS;
  fs.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  fs.n_residuals = problem.NumResiduals();
  fs.n_parameters = n_parameters;
  fs.chi2 = 2.0 * summary.final_cost;
  if (!fs.converged) fs.diagnostics.push_back(what + ": the solver did not converge (" + summary.message + ")");
  if (!summary.IsSolutionUsable()) {
    fs.diagnostics.push_back(what + ": no usable solution; nothing is determined");
    return out;
  }
  out.usable = true;
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t a = 0; a < blocks.size(); ++a)
    for (std::size_t b = a; b < blocks.size(); ++b) pairs.emplace_back(blocks[a].first, blocks[b].first);
  if (!covariance.Compute(pairs, &problem)) {
    fs.diagnostics.push_back(what + ": ceres::Covariance failed (rank-deficient Jacobian); no standard errors");
    return out;
  }
  int n = 0;
  std::vector<int> offset;
  for (const auto& b : blocks) offset.push_back(n), n += b.second;
  Eigen::MatrixXd C(n, n);
  for (std::size_t a = 0; a < blocks.size(); ++a)
    for (std::size_t b = a; b < blocks.size(); ++b) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(blocks[a].second, blocks[b].second);
      covariance.GetCovarianceBlock(blocks[a].first, blocks[b].first, block.data());
      C.block(offset[a], offset[b], blocks[a].second, blocks[b].second) = block;
      C.block(offset[b], offset[a], blocks[b].second, blocks[a].second) = block.transpose();
    }
  fs.rank = n_parameters;
  out.covariance = C;
  return out;
}

}  // namespace granlab::calibrate::detail
