// The velocity Verlet passes over contiguous particle ranges on vectors (Google Highway,
// dispatched at run time like the bond kernel). Each lane does the scalar pass's operations
// in its order with no fused multiply-add, so the results are the scalar loop's to the bit.
// Internal to dem (dem/simulation.cc).
#pragma once
#include <cstddef>

namespace granlab::dem::detail {

// The arrays a pass reads and writes (particles, dem/state.h).
struct VerletArrays {
  double *x, *y, *phi, *vx, *vy, *w, *fx, *fy, *t;
  const double *inv_m, *inv_I;
};

// Particles [lo, hi):  v += (dt/2) F / m,  F = 0,  x += dt v  (and the same for phi, w, T, I).
void kick_drift_clear_vector(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi);

// Particles [lo, hi): the last kick of one step and the first of the next, then as
// kick_drift_clear_vector: v += (dt/2) F / m twice (two roundings, as two passes would), F = 0,
// x += dt v.
void kick_kick_drift_clear_vector(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi);

// Particles [lo, hi):  v += (dt/2) F / m  (and the same for w, T, I).
void kick_vector(const VerletArrays& a, double dt, std::size_t lo, std::size_t hi);

}  // namespace granlab::dem::detail
