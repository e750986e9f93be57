// Residual of the DEM's mean wave readings against the continuum's readings of a trial law
// on the same block (continuum_fit.h):
//
//     r = S (c_cont(nu, E/rho = x E_over_rho_ref) - c_dem),   c = (c_l, c_s),  S^T S = Sigma_mean^-1
//
// The continuum is a simulation, so the functor is for ceres::NumericDiffCostFunction
// (central differences). `model` maps (nu, E/rho) to the continuum's readings, or to nothing
// when the trial law cannot be run (the residual then returns false and Ceres shrinks the step).
// `prefetch`, when given, sees every (nu, x) first, so that the Jacobian's points run side by
// side (calibrate/simulation_cache.h).
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "calibrate/elastic.h"
#include "calibrate/simulation_cache.h"

namespace granlab::calibrate {

using ContinuumSpeedModel = std::function<std::optional<WaveSpeeds>(const IsotropicConstants&)>;

struct ContinuumWaveResidual {
  ContinuumWaveResidual(ContinuumSpeedModel model, const WaveSpeeds& dem, const Eigen::Matrix2d& sqrt_information,
                        double E_over_rho_ref_m2_s2, std::shared_ptr<CentralDifferencePrefetch> prefetch = nullptr)
      : model_(std::move(model)), dem_(dem), S_(sqrt_information), E_over_rho_ref_m2_s2_(E_over_rho_ref_m2_s2),
        prefetch_(std::move(prefetch)) {}

  bool operator()(const double* const nu, const double* const x, double* residual) const {
    if (prefetch_) prefetch_->before({nu[0], x[0]});
    const std::optional<WaveSpeeds> c = model_({nu[0], x[0] * E_over_rho_ref_m2_s2_});
    if (!c) return false;
    const double d_l = c->c_l_m_s - dem_.c_l_m_s;
    const double d_s = c->c_s_m_s - dem_.c_s_m_s;
    residual[0] = S_(0, 0) * d_l + S_(0, 1) * d_s;
    residual[1] = S_(1, 0) * d_l + S_(1, 1) * d_s;
    return true;
  }

 private:
  ContinuumSpeedModel model_;
  WaveSpeeds dem_;
  Eigen::Matrix2d S_;
  double E_over_rho_ref_m2_s2_;
  std::shared_ptr<CentralDifferencePrefetch> prefetch_;
};

}  // namespace granlab::calibrate
