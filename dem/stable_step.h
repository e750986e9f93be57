// The stable step of velocity Verlet, dt_stable = 2 / omega_max, with omega_max^2 the
// largest eigenvalue of M^-1 K over the free translations and rotations (docs/physics.md
// section 5). K is the bond network's stiffness linearised at the current configuration
// (dem/linear_stiffness.h):
//     K = sum_bonds K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T,
// g the gradients of u_n, u_s and dpsi with respect to (x_i, y_i, phi_i, x_j, y_j, phi_j).
// The eigenvalue is taken from the symmetric A = M^-1/2 K M^-1/2: exactly (dense
// eigensolver) for small systems, by Lanczos with full reorthogonalisation plus its residual
// bound theta + |r| (an upper estimate) otherwise, and by Lanczos without a stored basis
// (the three-term recurrence, same bound) for large ones; Gershgorin's bound
// max_i sum_j |A_ij| is always reported as the guaranteed upper bound.
#pragma once
#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "dem/contact.h"
#include "dem/state.h"

namespace granlab::dem {

struct StableStep {
  double omega_max = 0;        // rad/s, the estimate the step uses
  double dt_stable_s = 0;      // 2 / omega_max
  double omega_gershgorin = 0; // guaranteed upper bound
  double omega_lower = 0;      // a Ritz value (lower bound), equal to omega_max when exact
  std::string method;          // "dense eigensolver", "Lanczos + residual bound", "contact bound"
};

// The step a run takes unless it is told otherwise, as a fraction of dt_stable (velocity
// Verlet is stable below 1): scenes (time.dt_fraction), the Griffith dynamic path and the
// commands all start from it.
inline constexpr double kDefaultDtFraction = 0.5;
// The largest fraction at which the shipped breaking runs' peak reaction and released energy
// no longer move with the step (docs/convergence.md); `granlab run` warns above it.
inline constexpr double kConvergedBreakingFraction = 0.125;

// Contacts, when present, bound the step too: a disk with up to six neighbours has
// omega^2 <= 12 (k_n + 3 k_t) / m_min (Gershgorin over one disk's contact springs).
//
// Above basis_free_above_dofs degrees of freedom (3 per particle) the estimate keeps no
// Lanczos basis and assembles no matrix (docs/physics.md section 5.4): memory 3 vectors of
// dofs plus 24 bytes per bond, where the reorthogonalised path keeps 151. Smaller systems take
// the dense or the reorthogonalised path, so their steps do not change.
inline constexpr std::size_t kBasisFreeAboveDofs = 60000;
StableStep stable_step(const Particles& p, const Bonds& b, const ContactParams* contacts = nullptr,
                       std::size_t basis_free_above_dofs = kBasisFreeAboveDofs);

namespace detail {
// A x by the matrix-free operator of the basis-free path (the bond law's gradients written
// out, dem/bond_law.h), A = M^-1/2 K M^-1/2: what tests hold to scaled_bond_stiffness.
Eigen::VectorXd apply_scaled_bond_operator(const Particles& p, const Bonds& b, const Eigen::VectorXd& x);
}  // namespace detail

}  // namespace granlab::dem
