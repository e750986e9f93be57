// Residual of the DEM's four mean wave readings (along the deposition: P, S; across it: P,
// S) against the continuum's readings of a trial orthotropic law (orthotropic_fit.h):
//
//     r_i = (c_cont_i(C = x ⊙ C_ref) - c_dem_i) / se_i,   i = 1..4,   C = (C11, C22, C12, C66) / rho
//
// tied: C12 follows C11 and C22 at the reference coupling, x12 = sqrt(x11 x22) (x[2] unused).
//
// The continuum is a simulation: the functor is for ceres::NumericDiffCostFunction (central
// differences). `model` maps C / rho to the four readings, or to nothing when the trial law
// cannot be run (not positive definite, or its stable step below the fixed step): the
// residual then returns false and Ceres shrinks the step. `prefetch`, when given, sees every x
// first, so that the Jacobian's points run side by side (calibrate/simulation_cache.h).
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "calibrate/simulation_cache.h"

namespace granlab::calibrate {

using OrthotropicSpeedModel = std::function<std::optional<std::array<double, 4>>(const std::array<double, 4>&)>;

struct OrthotropicWaveResidual {
  OrthotropicWaveResidual(OrthotropicSpeedModel model, const std::array<double, 4>& dem,
                          const std::array<double, 4>& se, const std::array<double, 4>& C_ref, bool tied,
                          std::shared_ptr<CentralDifferencePrefetch> prefetch = nullptr)
      : model_(std::move(model)), dem_(dem), se_(se), C_ref_(C_ref), tied_(tied), prefetch_(std::move(prefetch)) {}

  // C / rho of the scale factors x.
  static std::array<double, 4> stiffness(const double* x, const std::array<double, 4>& C_ref, bool tied) {
    std::array<double, 4> C;
    for (int k = 0; k < 4; ++k) C[k] = x[k] * C_ref[k];
    if (tied) C[2] = std::sqrt(x[0] * x[1]) * C_ref[2];
    return C;
  }

  bool operator()(const double* const x, double* residual) const {
    if (prefetch_) prefetch_->before({x[0], x[1], x[2], x[3]});
    const std::optional<std::array<double, 4>> c = model_(stiffness(x, C_ref_, tied_));
    if (!c) return false;
    for (int i = 0; i < 4; ++i) residual[i] = ((*c)[i] - dem_[i]) / se_[i];
    return true;
  }

 private:
  OrthotropicSpeedModel model_;
  std::array<double, 4> dem_, se_, C_ref_;
  bool tied_;
  std::shared_ptr<CentralDifferencePrefetch> prefetch_;
};

}  // namespace granlab::calibrate
