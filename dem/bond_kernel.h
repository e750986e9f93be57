// The co-rotational, exactly conservative bond (docs/physics.md section 3).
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
#include <cstdint>
#include <vector>

#include "dem/state.h"

namespace granlab::dem {

// The kernels thread a run only above these sizes: below them a barrier per bond colour and a
// parallel region per pass cost more than the work, so a run is one thread's work, and
// independent runs of such a sample go side by side on the threads instead
// (ensemble/ensemble.h; granlab run --plan says which a scene is).
constexpr std::size_t kThreadedBonds = 20000, kThreadedParticles = 50000;
inline bool runs_on_one_thread(std::size_t particles, std::size_t bonds) {
  return particles <= kThreadedParticles && bonds <= kThreadedBonds;
}

// Deformation measures of one bond at the current state (theta must be current).
struct BondStrain {
  double u_n = 0, u_s = 0, dpsi = 0;
};
BondStrain bond_strain(const Particles& p, const Bonds& b, std::size_t k);

// Gradients of u_n, u_s and dpsi with respect to the six degrees of freedom
// (x_i, y_i, phi_i, x_j, y_j, phi_j) at the current configuration: the rows of the bond's
// linearised stiffness K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T.
struct BondGradients {
  int dof[6];
  double gn[6], gs[6], gr[6];
};
BondGradients bond_gradients(const Particles& p, const Bonds& b, std::size_t k);

// Adds every intact bond's forces and torques to p.fx, p.fy, p.t and advances the
// unwrapped bond angles b.theta. Returns the total bond strain energy U.
double add_bond_forces(Particles& p, Bonds& b);

// Bond strain energy without touching forces (the angles must be current).
double bond_energy(const Particles& p, const Bonds& b);

// A colouring of the bonds: no two bonds of one colour share a particle, so each colour's
// bonds can add their forces in parallel without races, and every particle receives its
// bond forces in the same order whatever the thread count (bit-identical results).
struct BondSchedule {
  std::vector<std::uint32_t> order;       // bond indices, colour by colour
  std::vector<std::size_t> colour_start;  // colour c is order[colour_start[c] .. colour_start[c+1])
  bool contiguous = false;                // order is the identity (bonds stored colour by colour)
  std::size_t colours() const { return colour_start.empty() ? 0 : colour_start.size() - 1; }
};
// Greedy colouring in bond order (at most max degree + 1 colours: 4 for a square lattice).
BondSchedule colour_bonds(const Bonds& b, std::size_t n_particles);

// Which code computes the coloured bond forces: the scalar loop, or the vector kernel
// (Google Highway; AVX-512, AVX2 or SSE4 where the processor has them, 128-bit emulation on
// baseline x86-64), chosen at run time. Both give the same bits (dem/bond_kernel_vector.cc).
enum class BondKernel { kScalar, kVector };

// The instruction set a kernel runs on here: "scalar", or Highway's target name.
const char* bond_kernel_target(BondKernel kernel);

// The same forces as add_bond_forces, colour by colour, over OpenMP threads when the
// scene is large enough to pay for them. Energy is not accumulated (bond_energy gives it).
void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule, BondKernel kernel = BondKernel::kVector);

}  // namespace granlab::dem
