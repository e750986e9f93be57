// Residual of one packing's measured wave speeds against an isotropic plane-strain solid.
//
// Plane strain, isotropic (the paper's Eqs. 2-3 inverted; rho is the bulk density):
//
//     c_s^2 = mu / rho = (E/rho) / (2 (1 + nu))
//     c_l^2 = (lambda + 2 mu) / rho = c_s^2 * 2 (1 - nu) / (1 - 2 nu)
//
// The residual is the whitened speed misfit  r = S (c_model - c_measured),  with
// c = (c_l, c_s) and S the square root of the measurements' information matrix
// (S^T S = Sigma^-1), so that |r|^2 is a chi^2. The fitted E/rho is carried as
// E/rho = x * E_over_rho_ref_m2_s2 to keep both parameters of order one.
#pragma once
#include <cmath>

#include <Eigen/Core>

namespace granlab::calibrate {

struct IsotropicWaveResidual {
  IsotropicWaveResidual(double c_l_m_s, double c_s_m_s, const Eigen::Matrix2d& sqrt_information,
                        double E_over_rho_ref_m2_s2)
      : c_l_m_s_(c_l_m_s), c_s_m_s_(c_s_m_s), S_(sqrt_information),
        E_over_rho_ref_m2_s2_(E_over_rho_ref_m2_s2) {}

  template <typename T>
  bool operator()(const T* const nu, const T* const x, T* residual) const {
    using std::sqrt;
    const T E_over_rho = x[0] * E_over_rho_ref_m2_s2_;
    const T c_s = sqrt(E_over_rho / (2.0 * (1.0 + nu[0])));
    const T c_l = c_s * sqrt(2.0 * (1.0 - nu[0]) / (1.0 - 2.0 * nu[0]));
    const T d_l = c_l - c_l_m_s_;
    const T d_s = c_s - c_s_m_s_;
    residual[0] = S_(0, 0) * d_l + S_(0, 1) * d_s;
    residual[1] = S_(1, 0) * d_l + S_(1, 1) * d_s;
    return true;
  }

 private:
  double c_l_m_s_;
  double c_s_m_s_;
  Eigen::Matrix2d S_;
  double E_over_rho_ref_m2_s2_;
};

}  // namespace granlab::calibrate
