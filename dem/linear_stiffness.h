// The bond network linearised at the current configuration (docs/physics.md section 5):
//     K = sum_bonds K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T,
// g the gradients of u_n, u_s and dpsi with respect to (x_i, y_i, phi_i, x_j, y_j, phi_j)
// (dem/bond_kernel.h), over 3 dofs (x, y, phi) per particle. The stable step
// (dem/stable_step.h) takes its largest eigenvalue, the static path (dem/static/static_network.h)
// solves with it; both assemble it here.
#pragma once
#include <cstddef>

#include <Eigen/SparseCore>

#include "dem/bond_law.h"
#include "dem/state.h"

namespace granlab::dem {

// Calls entry(row_dof, column_dof, K_rc) for every entry of every intact bond's block, bond
// by bond and row by row (zero entries included: the caller decides what to keep).
template <class Entry>
void for_each_stiffness_entry(const Particles& p, const Bonds& b, Entry&& entry) {
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const BondBlock B = linear_bond_block(p, b, k);
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) entry(B.dof[a], B.dof[c], B.K[a][c]);
  }
}

// Scaled stiffness A = M^-1/2 K M^-1/2 over the free degrees of freedom (3 per particle;
// kinematic ones have a zero scale, so their rows and columns are empty).
Eigen::SparseMatrix<double> scaled_bond_stiffness(const Particles& p, const Bonds& b);

}  // namespace granlab::dem
