// The elastic relations every library shares: wave speeds and isotropic constants (Eqs. 2-3,
// docs/physics.md section 6.1.2), and the plane reductions of a solid (section 7.1).
// Header-only and exact: each expression is written once, here.
#pragma once
#include <Eigen/Core>
#include <cmath>

namespace granlab::elastic {

struct IsotropicConstants {
  double nu = 0.0;
  double E_over_rho_m2_s2 = 0.0;
};

// Eqs. 2-3, from the P and S speeds of plane waves:
//   nu    = (c_l^2 - 2 c_s^2) / (2 (c_l^2 - c_s^2))
//   E/rho = c_s^2 (2 + (c_l^2 - 2 c_s^2) / (c_l^2 - c_s^2)) = 2 c_s^2 (1 + nu)
// A pair with 3 c_l^2 <= 4 c_s^2 has nu <= -1: no elastic solid has it.
inline IsotropicConstants isotropic_from_speeds(double c_l_m_s, double c_s_m_s) {
  const double l2 = c_l_m_s * c_l_m_s, s2 = c_s_m_s * c_s_m_s;
  IsotropicConstants k;
  k.nu = (l2 - 2.0 * s2) / (2.0 * (l2 - s2));
  k.E_over_rho_m2_s2 = s2 * (2.0 + (l2 - 2.0 * s2) / (l2 - s2));
  return k;
}
inline bool speeds_admissible(double c_l_m_s, double c_s_m_s) {
  return c_s_m_s > 0.0 && 3.0 * c_l_m_s * c_l_m_s > 4.0 * c_s_m_s * c_s_m_s;
}

// The inverse of Eqs. 2-3: c_s^2 = (E/rho) / (2 (1 + nu)), c_l^2 = c_s^2 2 (1 - nu) / (1 - 2 nu).
inline double shear_speed(double E_over_rho_m2_s2, double nu) { return std::sqrt(E_over_rho_m2_s2 / (2.0 * (1.0 + nu))); }
inline double longitudinal_speed(double E_over_rho_m2_s2, double nu) {
  return shear_speed(E_over_rho_m2_s2, nu) * std::sqrt(2.0 * (1.0 - nu) / (1.0 - 2.0 * nu));
}

// Shear modulus G = E / (2 (1 + nu)).
inline double shear_modulus(double E, double nu) { return E / (2.0 * (1.0 + nu)); }
// Plane-strain crack modulus E' = E / (1 - nu^2) (G = K_I^2 / E').
inline double plane_strain_modulus(double E, double nu) { return E / (1 - nu * nu); }
// Uniaxial-strain (P-wave) modulus M = E (1 - nu) / ((1 + nu)(1 - 2 nu)).
inline double uniaxial_strain_modulus(double E, double nu) { return E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)); }

// Plane stiffness per unit thickness, sigma = C eps with Voigt vectors
// sigma = (s_xx, s_yy, s_xy), eps = (e_xx, e_yy, gamma_xy = 2 e_xy):
//   plane strain: C = E/((1+nu)(1-2nu)) [[1-nu, nu, 0], [nu, 1-nu, 0], [0, 0, (1-2nu)/2]]
//   plane stress: C = E/(1-nu^2)        [[1, nu, 0], [nu, 1, 0], [0, 0, (1-nu)/2]]
inline Eigen::Matrix3d plane_strain_stiffness(double E, double nu) {
  const double f = E / ((1.0 + nu) * (1.0 - 2.0 * nu));
  Eigen::Matrix3d C;
  C << f * (1 - nu), f * nu, 0, f * nu, f * (1 - nu), 0, 0, 0, f * (1 - 2 * nu) / 2;
  return C;
}
inline Eigen::Matrix3d plane_stress_stiffness(double E, double nu) {
  const double f = E / (1.0 - nu * nu);
  Eigen::Matrix3d C;
  C << f, f * nu, 0, f * nu, f, 0, 0, 0, f * (1 - nu) / 2;
  return C;
}
// Orthotropic plane stiffness on the axes x, y: [[C11, C12, 0], [C12, C22, 0], [0, 0, C66]].
inline Eigen::Matrix3d orthotropic_stiffness(double C11, double C22, double C12, double C66) {
  Eigen::Matrix3d C;
  C << C11, C12, 0, C12, C22, 0, 0, 0, C66;
  return C;
}

}  // namespace granlab::elastic
