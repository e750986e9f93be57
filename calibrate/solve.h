// Shared by the fits: solve a Ceres problem whose parameters are scalar blocks, then take
// the standard errors from ceres::Covariance (DENSE_SVD).
//
// A weighted least-squares problem  min sum_i |r_i(p)|^2  has, at its solution, the
// covariance  C = (J^T J)^-1  when each r_i is whitened by its measurement error. When the
// errors are unknown the residuals carry unit weights and C is scaled by the reduced chi^2,
// s^2 = sum_i r_i^2 / (n - p), the residual variance.
//
// Rank deficiency: the singular values of J decide it with Ceres's own threshold
// (sigma_min / sigma_max < 1e-7, i.e. min_reciprocal_condition_number = 1e-14). A parameter
// with weight in the null space is undetermined (its entry in `determined` is false); the
// others get their standard errors from the pseudo-inverse (Covariance with null_space_rank).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ceres/ceres.h>
#include <Eigen/Core>

#include "calibrate/estimate.h"

namespace granlab::calibrate::detail {

enum class SigmaScale { kFromWeights, kReducedChi2 };

struct Solved {
  FitSummary summary;
  std::vector<bool> determined;      // per parameter block
  std::vector<double> sigma;         // per block, in the solver's parameterisation; < 0 if none
};

// `blocks` are the scalar parameter blocks of `problem`, `names` their names for messages,
// `what` names the fit in diagnostics.
Solved solve(ceres::Problem& problem, const std::vector<double*>& blocks,
             const std::vector<std::string>& names, SigmaScale scale, const std::string& what);

// The fits through a simulation (numeric differences, a few expensive residuals): DENSE_QR,
// silent, parameter tolerance 1e-8, stopping early once chi^2 = 2 cost is below chi2_target.
ceres::Solver::Summary solve_until(ceres::Problem& problem, int max_iterations, double function_tolerance,
                                   double chi2_target);

// The skeleton every fit through a simulation ends with: solve_until, the summary's counts and
// verdicts (converged, iterations, chi^2, residuals, parameters; diagnostics prefixed by
// `what`), then the covariance of the parameter blocks (pairs of block and size) with
// DENSE_SVD: the residuals whitened by the DEM's errors of the mean, no chi^2 rescaling.
struct Until {
  int max_iterations = 0;
  double function_tolerance = 0, chi2_target = 0;
};
struct ThroughSimulation {
  bool usable = false;                        // false: nothing is determined
  std::optional<Eigen::MatrixXd> covariance;  // the blocks' ambient coordinates, in order
};
ThroughSimulation solve_through_simulation(ceres::Problem& problem, const std::vector<std::pair<double*, int>>& blocks,
                                           int n_parameters, const Until& until, const std::string& what,
                                           FitSummary& fs);

}  // namespace granlab::calibrate::detail
