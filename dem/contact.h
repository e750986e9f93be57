// Contacts between unbonded disks: linear spring-dashpot with Coulomb friction
// (Cundall & Strack), found through a cell list with a Verlet skin.
//
// With overlap delta = R_i + R_j - d > 0 and relative velocity of j's surface against i's
// at the contact, v_n = v_rel . n, v_t = (v_j - v_i) . t - (w_i R_i + w_j R_j):
//     f_n = max(0, k_n delta - c_n v_n)
//     xi += v_t dt,  f_t = -k_t xi, limited to |f_t| <= mu f_n (xi rescaled on slip)
//     F_j = f_n n + f_t t = -F_i,   T_i = T_j' = -R f_t on each disk.
// The normal spring switches on and off within a step, where the step's trapezoid of its force
// (the work velocity Verlet does) and its energy differ at first order in the step: the
// difference is booked as `onset`, either sign (docs/physics.md section 5.5).
// The candidate list holds every unbonded pair closer than R_i + R_j + skin; it is rebuilt
// only when some particle has moved more than skin / 2 since the last build, so a bonded
// sample at rest pays nothing but the displacement check.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/state.h"

namespace granlab::dem {

struct ContactParams {
  double kn_N_m = 0;       // normal stiffness per unit thickness
  double kt_N_m = 0;       // tangential stiffness
  double damping_ratio = 0.0;  // fraction of critical damping of the normal spring
  double friction = 0.5;   // Coulomb coefficient
  double skin_m = 0;       // Verlet skin
};

struct ContactState {
  std::vector<std::uint64_t> pair;  // (i << 32) | j, i < j, sorted
  std::vector<double> xi;           // tangential spring elongation per pair
  std::vector<double> fdx, fdy;     // normal dashpot force on j per pair, last evaluation
  std::vector<double> x_ref, y_ref; // positions at the last build
  std::vector<std::uint64_t> bonded;  // sorted keys of intact bonds, excluded from contact
  std::vector<std::int32_t> cell_head, cell_next;  // scratch of the cell list
  std::uint64_t builds = 0;
  bool stale = true;                // force a rebuild (after bonds break)
  double energy = 0;                // current spring energy
  double dissipated = 0;            // cumulative dashpot and friction dissipation (see below)
  double onset = 0;                 // cumulative kink term of onsets and separations (below)
};

inline std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) {
  return i < j ? (std::uint64_t(i) << 32) | j : (std::uint64_t(j) << 32) | i;
}

// Marks the intact bonds' pairs as excluded from contact.
void set_bonded_pairs(ContactState& cs, const Bonds& b);

// Rebuilds the candidate list if needed, then adds contact forces and torques.
void add_contact_forces(Particles& p, ContactState& cs, const ContactParams& cp, double dt);

// A pair whose bond just broke and that overlaps: the normal spring's force k_n delta n added
// to p at the current positions (no dashpot, the tangential spring unstretched). Returns its
// energy k_n delta^2 / 2, 0 without overlap. The candidate list takes the pair at its next
// build (set_bonded_pairs marks it stale).
double add_contact_spring(Particles& p, const ContactParams& cp, int i, int j);

}  // namespace granlab::dem
