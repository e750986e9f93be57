// The co-rotational, exactly conservative bond (physics.md section 3).
//
// For a bond (i, j): d = |x_j - x_i|, n = (x_j - x_i) / d, t = (-n_y, n_x), omega the
// unwrapped bond-line angle. With Rs = R_i + R_j,
//     u_n  = d - d0                                        stretch
//     u_s  = Rs (omega - omega0) - (R_i phi_i + R_j phi_j) shear of the bond material
//     dpsi = phi_j - phi_i                                 rolling
//     U    = K_n u_n^2 / 2 + K_s u_s^2 / 2 + K_r dpsi^2 / 2
// and forces and torques are minus the gradient of U:
//     F_j = -K_n u_n n - K_s u_s Rs / d t,   F_i = -F_j
//     T_i =  K_s u_s R_i + K_r dpsi,         T_j = K_s u_s R_j - K_r dpsi
#pragma once
#include <cstddef>

#include "dem/state.h"

namespace granlab::dem {

// Deformation measures of one bond at the current state (theta must be current).
struct BondStrain {
  double u_n = 0, u_s = 0, dpsi = 0;
};
BondStrain bond_strain(const Particles& p, const Bonds& b, std::size_t k);

// Adds every intact bond's forces and torques to p.fx, p.fy, p.t and advances the
// unwrapped bond angles b.theta. Returns the total bond strain energy U.
double add_bond_forces(Particles& p, Bonds& b);

// Bond strain energy without touching forces (the angles must be current).
double bond_energy(const Particles& p, const Bonds& b);

}  // namespace granlab::dem
