// The bond law, written once (docs/physics.md section 3): the co-rotational, exactly
// conservative bond of the strip model. This header is the reference; every other evaluation
// of the law is a specialisation for speed, held to these functions by tests:
//
//   the scalar force loop (dem/bond_force_scalar.h)      bond_load itself
//   the vector kernel (dem/bond_kernel_vector.cc)        bit for bit (tests/dem/bond_kernel_vector_test.cc)
//   the stable step's matrix-free operator               to 1e-13 of the assembled K
//     (dem/stable_step.cc)                               (tests/dem/bond_law_test.cc)
//   the static factor's rank updates (dem/static/static_factor.cc)  bond_block of the stiffness change
//
// For a bond (i, j): d = |x_j - x_i|, n = (x_j - x_i) / d, t = (-n_y, n_x), theta the
// unwrapped bond-line angle, Rs = R_i + R_j, q = Rs / d:
//     u_n  = d - d0                                          stretch
//     u_s  = Rs (theta - theta0) - (R_i phi_i + R_j phi_j)   shear of the bond material
//     dpsi = phi_j - phi_i                                   rolling
//     U    = K_n u_n^2 / 2 + K_s u_s^2 / 2 + K_r dpsi^2 / 2
// and the forces and torques are minus the gradient of U:
//     F_j = -K_n u_n n - K_s u_s q t = -F_i,
//     T_i =  K_s u_s R_i + K_r dpsi,   T_j = K_s u_s R_j - K_r dpsi.
// Linearised at the current configuration (docs/physics.md section 5), with g_n, g_s, g_r the
// gradients of u_n, u_s, dpsi over (x_i, y_i, phi_i, x_j, y_j, phi_j):
//     K_b = K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T,
//     g_n = (-n, 0, n, 0),   g_s = (q n_y, -q n_x, -R_i, -q n_y, q n_x, -R_j),   g_r = (0, 0, -1, 0, 0, 1).
#pragma once
#include <cstddef>

#include "dem/state.h"

namespace granlab::dem {

// The three deformation measures of one bond.
struct BondStrain {
  double u_n = 0, u_s = 0, dpsi = 0;
};

// U of a bond with stiffnesses (kn, ks, kr) at strain s.
inline double bond_energy(const BondStrain& s, double kn, double ks, double kr) {
  return 0.5 * (kn * s.u_n * s.u_n + ks * s.u_s * s.u_s + kr * s.dpsi * s.dpsi);
}

// The bond's kinematics at the current positions: its direction, 1/d, radii and strains.
struct BondPose {
  double nx, ny, inv_d, ri, rj, rs, u_n, u_s, dpsi;
};

// The force on j (on i it is minus this) and the torques on i and j.
struct BondLoad {
  double Fx, Fy, Ti, Tj;
};

// The load of stiffnesses (kn, ks, kr) at a pose. Linear in the stiffnesses, so the change of
// a bond's load when its crack grows is the load of the stiffness change.
inline BondLoad bond_load(const BondPose& q, double kn, double ks, double kr) {
  const double fn = -kn * q.u_n;
  const double ts = ks * q.u_s, ft = -ts * q.rs * q.inv_d;
  const double tr = kr * q.dpsi;
  return {fn * q.nx - ft * q.ny, fn * q.ny + ft * q.nx, ts * q.ri + tr, ts * q.rj - tr};
}

// The gradients g_n, g_s, g_r and the global dofs (3 per particle) of their entries.
struct BondGradients {
  int dof[6];
  double gn[6], gs[6], gr[6];
};
inline BondGradients bond_gradients(int i, int j, double nx, double ny, double q, double ri, double rj) {
  return {{3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2},
          {-nx, -ny, 0, nx, ny, 0},
          {q * ny, -q * nx, -ri, -q * ny, q * nx, -rj},
          {0, 0, -1, 0, 0, 1}};
}

// Entry (a, c) of K_b for stiffnesses (kn, ks, kr) (or their changes: K_b is linear in them).
inline double bond_block_entry(const BondGradients& g, double kn, double ks, double kr, int a, int c) {
  return kn * g.gn[a] * g.gn[c] + ks * g.gs[a] * g.gs[c] + kr * g.gr[a] * g.gr[c];
}

// One bond's 6 x 6 block K_b and the global dofs of its rows and columns.
struct BondBlock {
  int dof[6];
  double K[6][6];
};
inline BondBlock bond_block(const BondGradients& g, double kn, double ks, double kr) {
  BondBlock B;
  for (int a = 0; a < 6; ++a) {
    B.dof[a] = g.dof[a];
    for (int c = 0; c < 6; ++c) B.K[a][c] = bond_block_entry(g, kn, ks, kr, a, c);
  }
  return B;
}

// The law on a sample's arrays (dem/bond_kernel.cc): bond k's strain (theta must be current),
// its gradients at the current positions, its block with the bond's own stiffnesses.
BondStrain bond_strain(const Particles& p, const Bonds& b, std::size_t k);
BondGradients bond_gradients(const Particles& p, const Bonds& b, std::size_t k);
BondBlock linear_bond_block(const Particles& p, const Bonds& b, std::size_t k);

}  // namespace granlab::dem
