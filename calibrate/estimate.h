// What every fit reports besides its estimates (Estimate, the fitted quantity with its
// standard error, is the law file's quantity type: core/law.h).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/law.h"

namespace granlab::calibrate {

// How a fit went and what it could not determine.
struct FitSummary {
  bool converged = false;
  int iterations = 0;
  int n_residuals = 0;
  int n_parameters = 0;
  int rank = 0;                   // numerical rank of the weighted Jacobian at the solution
  double chi2 = 0.0;              // sum of squared (weighted, robustified) residuals: 2 * cost
  std::optional<double> reduced_chi2;  // chi2 / (n_residuals - rank), when that is positive
  std::string sigma_basis;        // how the standard errors were scaled (see each fit's header)
  std::vector<std::string> diagnostics;
};

}  // namespace granlab::calibrate
