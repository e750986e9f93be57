// The bond force of one bond (the law of dem/bond_law.h, docs/physics.md section 3) on the
// kernels' arrays, shared by the scalar loop
// (dem/bond_kernel.cc) and the vector kernel's remainders and special lanes
// (dem/bond_kernel_vector.cc), so that both give the same bits. Internal to dem.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "dem/bond_law.h"
#include "dem/state.h"

namespace granlab::dem::detail {

// The angle the bond line turned through since the last evaluation, from the old and new
// unit directions u and n: sin(dtheta) = u x n. The line turns by far less than 0.05 rad
// per step, where asin(s) = s + s^3/6 + 3 s^5/40 + 5 s^7/112 + 35 s^9/1152 + 63 s^11/2816
// is exact to 1e-16 relative and needs no division; larger turns (a free spinning cluster
// at a big step) take atan2(u x n, u . n).
inline bool small_turn(double s, double dot) { return dot > 0.0 && std::abs(s) < 0.05; }
inline double asin_series(double s) {
  const double s2 = s * s;
  return s * (1.0 + s2 * (1.0 / 6 + s2 * (3.0 / 40 + s2 * (5.0 / 112 + s2 * (35.0 / 1152 + s2 * (63.0 / 2816))))));
}
inline double turn(double ux, double uy, double nx, double ny) {
  const double s = ux * ny - uy * nx, dot = ux * nx + uy * ny;
  return small_turn(s, dot) ? asin_series(s) : std::atan2(s, dot);
}

// Every array the bond forces read or write, as restrict pointers.
struct BondArrays {
  const double *__restrict x, *__restrict y, *__restrict phi, *__restrict r;          // particles, read
  double *__restrict fx, *__restrict fy, *__restrict tq;                               // particles, added to
  const std::int32_t *__restrict bi, *__restrict bj;                                   // bonds, read
  const std::uint8_t* __restrict broken;
  const double *__restrict d0, *__restrict theta0, *__restrict kn, *__restrict ks, *__restrict kr;
  double *__restrict th, *__restrict ux, *__restrict uy;                               // bonds, advanced
};

inline BondArrays bond_arrays(Particles& p, Bonds& b) {
  return {p.x.data(),  p.y.data(),  p.phi.data(),    p.r.data(),      p.fx.data(), p.fy.data(),
          p.t.data(),  b.i.data(),  b.j.data(),      b.broken.data(), b.d0.data(), b.theta0.data(),
          b.kn.data(), b.ks.data(), b.kr.data(),     b.theta.data(),  b.ux.data(), b.uy.data()};
}

// Bond k's pose (dem/bond_law.h) from the arrays, its angle and direction advanced: one
// reciprocal and one square root per bond.
inline BondPose bond_pose(const BondArrays& a, std::size_t k) {
  const int i = a.bi[k], j = a.bj[k];
  const double dx = a.x[j] - a.x[i], dy = a.y[j] - a.y[i];
  const double d = std::sqrt(dx * dx + dy * dy), inv_d = 1.0 / d;
  const double nx = dx * inv_d, ny = dy * inv_d;
  const double theta = a.th[k] + turn(a.ux[k], a.uy[k], nx, ny);
  a.th[k] = theta;
  a.ux[k] = nx;
  a.uy[k] = ny;
  const double ri = a.r[i], rj = a.r[j], rs = ri + rj;
  const double u_n = d - a.d0[k];
  const double u_s = rs * (theta - a.theta0[k]) - (ri * a.phi[i] + rj * a.phi[j]);
  const double dpsi = a.phi[j] - a.phi[i];
  return {nx, ny, inv_d, ri, rj, rs, u_n, u_s, dpsi};
}
inline BondLoad bond_law(const BondArrays& a, std::size_t k) {
  return bond_load(bond_pose(a, k), a.kn[k], a.ks[k], a.kr[k]);
}

// Bond k's forces and torques added to its particles (nothing for a broken bond).
inline void bond_force(const BondArrays& a, std::size_t k) {
  if (a.broken[k]) return;
  const BondLoad L = bond_law(a, k);
  const int i = a.bi[k], j = a.bj[k];
  a.fx[j] += L.Fx;
  a.fy[j] += L.Fy;
  a.fx[i] -= L.Fx;
  a.fy[i] -= L.Fy;
  a.tq[i] += L.Ti;
  a.tq[j] += L.Tj;
}

// A run of `count` bonds, the bond of slot m being bonds[m] (or k0 + m when bonds is null),
// and the records of their loads: bond m's i end is end m, its j end end count + m, and
// end e's record is (X[e], Y[e], T[e]) with X = rec, Y = rec + 2 count, T = rec + 4 count
// (fields apart, so that a vector of bonds stores each field with contiguous stores).
// A run whose bonds all have both ends in one block of particles may also carry the block's
// positions packed as (x, y, phi, r) per particle, particle p at packed + 4 (p - base): one
// load per bond end instead of four gathers.
struct RecordRun {
  const std::uint32_t* bonds;
  std::size_t k0, count;
  double* rec;
  const double* packed = nullptr;
  std::size_t base = 0;
  std::size_t bond(std::size_t m) const { return bonds ? bonds[m] : k0 + m; }
  double* X() const { return rec; }
  double* Y() const { return rec + 2 * count; }
  double* T() const { return rec + 4 * count; }
};

// Bond k = run.bond(m)'s load as the records of its two ends, to be added to the particles
// later: (-F_x, -F_y, T_i) for i, (F_x, F_y, T_j) for j; zeros for a broken bond. Adding -F
// is subtracting F, to the bit. The particles' sums start from +0 (the cleared forces), and
// a sum that starts from +0 never becomes -0, so a broken bond's zeros leave every sum's
// bits as if it had been skipped.
inline void bond_records(const BondArrays& a, const RecordRun& run, std::size_t m) {
  const std::size_t k = run.bond(m), i = m, j = run.count + m;
  double *X = run.X(), *Y = run.Y(), *T = run.T();
  if (a.broken[k]) {
    X[i] = Y[i] = T[i] = X[j] = Y[j] = T[j] = 0.0;
    return;
  }
  const BondLoad L = bond_law(a, k);
  X[i] = -L.Fx, Y[i] = -L.Fy, T[i] = L.Ti;
  X[j] = L.Fx, Y[j] = L.Fy, T[j] = L.Tj;
}
inline void bond_records_range(const BondArrays& a, const RecordRun& run, std::size_t lo, std::size_t hi) {
  for (std::size_t m = lo; m < hi; ++m) bond_records(a, run, m);
}

// The bonds order[lo..hi), or lo..hi themselves when order is null.
inline void bond_force_range(const BondArrays& a, const std::uint32_t* order, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  for (std::ptrdiff_t q = lo; q < hi; ++q) bond_force(a, order ? order[q] : std::size_t(q));
}

}  // namespace granlab::dem::detail
