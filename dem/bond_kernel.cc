#include "dem/bond_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/threads.h"

namespace granlab::dem {

namespace {
// Wraps an angle increment into (-pi, pi]: the bond line turns far less than pi per step.
inline double wrap(double a) {
  if (a > M_PI) return a - 2.0 * M_PI;
  if (a <= -M_PI) return a + 2.0 * M_PI;
  return a;
}
// The angle the bond line turned through since the last evaluation, from the old and new
// unit directions u and n: sin(dtheta) = u x n. The line turns by far less than 0.05 rad
// per step, where asin(s) = s + s^3/6 + 3 s^5/40 + 5 s^7/112 + 35 s^9/1152 + 63 s^11/2816
// is exact to 1e-16 relative and needs no division; larger turns (a free spinning cluster
// at a big step) take atan2(u x n, u . n).
inline double turn(double ux, double uy, double nx, double ny) {
  const double s = ux * ny - uy * nx, dot = ux * nx + uy * ny;
  if (dot > 0.0 && std::abs(s) < 0.05) {
    const double s2 = s * s;
    return s * (1.0 + s2 * (1.0 / 6 + s2 * (3.0 / 40 + s2 * (5.0 / 112 + s2 * (35.0 / 1152 + s2 * (63.0 / 2816))))));
  }
  return std::atan2(s, dot);
}

}  // namespace

BondGradients bond_gradients(const Particles& p, const Bonds& b, std::size_t k) {
  const int i = b.i[k], j = b.j[k];
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
  const double nx = dx / d, ny = dy / d, tx = -ny, ty = nx, rs = p.r[i] + p.r[j];
  return {{3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2},
          {-nx, -ny, 0, nx, ny, 0},
          {-rs / d * tx, -rs / d * ty, -p.r[i], rs / d * tx, rs / d * ty, -p.r[j]},
          {0, 0, -1, 0, 0, 1}};
}

BondStrain bond_strain(const Particles& p, const Bonds& b, std::size_t k) {
  const int i = b.i[k], j = b.j[k];
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
  const double d = std::sqrt(dx * dx + dy * dy);
  BondStrain s;
  s.u_n = d - b.d0[k];
  s.u_s = (p.r[i] + p.r[j]) * (b.theta[k] - b.theta0[k]) - (p.r[i] * p.phi[i] + p.r[j] * p.phi[j]);
  s.dpsi = p.phi[j] - p.phi[i];
  return s;
}

namespace {

// Forces of the bonds order[lo..hi) (one colour: no two share a particle); a null order
// means the bonds lo..hi themselves. With d = |x_j - x_i|, n = (x_j - x_i)/d, t = n rotated
// by +90 degrees and r_s = r_i + r_j (docs/physics.md section 3):
//     u_n = d - d0,  u_s = r_s (theta - theta0) - (r_i phi_i + r_j phi_j),  dpsi = phi_j - phi_i,
//     F_j = -k_n u_n n - k_s u_s (r_s / d) t = -F_i,
//     T_i = k_s u_s r_i + k_r dpsi,  T_j = k_s u_s r_j - k_r dpsi.
// One reciprocal and one square root per bond; every array through a restrict pointer.
inline void bond_force_range(Particles& p, Bonds& b, const std::uint32_t* order, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict phi = p.phi.data();
  const double* __restrict r = p.r.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict tq = p.t.data();
  const std::int32_t* __restrict bi = b.i.data();
  const std::int32_t* __restrict bj = b.j.data();
  const std::uint8_t* __restrict broken = b.broken.data();
  const double* __restrict d0 = b.d0.data();
  const double* __restrict theta0 = b.theta0.data();
  const double* __restrict kn = b.kn.data();
  const double* __restrict ks = b.ks.data();
  const double* __restrict kr = b.kr.data();
  double* __restrict th = b.theta.data();
  double* __restrict ux = b.ux.data();
  double* __restrict uy = b.uy.data();
  for (std::ptrdiff_t q = lo; q < hi; ++q) {
    const std::size_t k = order ? order[q] : std::size_t(q);
    if (broken[k]) continue;
    const int i = bi[k], j = bj[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d = std::sqrt(dx * dx + dy * dy), inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    const double theta = th[k] + turn(ux[k], uy[k], nx, ny);
    th[k] = theta;
    ux[k] = nx;
    uy[k] = ny;
    const double ri = r[i], rj = r[j], rs = ri + rj;
    const double u_n = d - d0[k];
    const double u_s = rs * (theta - theta0[k]) - (ri * phi[i] + rj * phi[j]);
    const double dpsi = phi[j] - phi[i];
    const double fn = -kn[k] * u_n;
    const double ts = ks[k] * u_s, ft = -ts * rs * inv_d;
    const double Fx = fn * nx - ft * ny, Fy = fn * ny + ft * nx;
    fx[j] += Fx;
    fy[j] += Fy;
    fx[i] -= Fx;
    fy[i] -= Fy;
    const double tr = kr[k] * dpsi;
    tq[i] += ts * ri + tr;
    tq[j] += ts * rj - tr;
  }
}

}  // namespace

double add_bond_forces(Particles& p, Bonds& b) {
  bond_force_range(p, b, nullptr, 0, std::ptrdiff_t(b.size()));
  return bond_energy(p, b);
}

BondSchedule colour_bonds(const Bonds& b, std::size_t n_particles) {
  // used[k] holds a bit per colour already taken at particle k (64 colours are plenty:
  // a disk has at most six neighbours in contact range of a bonding gap).
  std::vector<std::uint64_t> used(n_particles, 0);
  std::vector<int> colour(b.size());
  int n_colours = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint64_t taken = used[b.i[k]] | used[b.j[k]];
    int c = 0;
    while (c < 64 && (taken >> c & 1u)) ++c;
    if (c == 64) throw std::runtime_error("bond colouring: a particle has more than 64 bonds");
    colour[k] = c;
    used[b.i[k]] |= std::uint64_t(1) << c;
    used[b.j[k]] |= std::uint64_t(1) << c;
    n_colours = std::max(n_colours, c + 1);
  }
  BondSchedule s;
  s.colour_start.assign(std::size_t(n_colours) + 1, 0);
  for (int c : colour) ++s.colour_start[std::size_t(c) + 1];
  for (int c = 0; c < n_colours; ++c) s.colour_start[c + 1] += s.colour_start[c];
  s.order.resize(b.size());
  std::vector<std::size_t> next(s.colour_start.begin(), s.colour_start.end() - 1);
  for (std::size_t k = 0; k < b.size(); ++k) s.order[next[colour[k]]++] = std::uint32_t(k);
  s.contiguous = true;
  for (std::size_t q = 0; q < s.order.size() && s.contiguous; ++q) s.contiguous = s.order[q] == q;
  return s;
}

void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule) {
  const std::uint32_t* order = schedule.contiguous ? nullptr : schedule.order.data();
  const std::size_t nc = schedule.colours();
  // Threads pay off above a few tens of thousands of bonds (a barrier per colour); below,
  // no parallel region is entered at all. Either way each colour runs in index order
  // within a thread's static chunk, so the sums per particle do not depend on threads.
  if (b.size() <= kThreadedBonds) {
    for (std::size_t c = 0; c < nc; ++c)
      bond_force_range(p, b, order, std::ptrdiff_t(schedule.colour_start[c]), std::ptrdiff_t(schedule.colour_start[c + 1]));
    return;
  }
#pragma omp parallel
  for (std::size_t c = 0; c < nc; ++c) {
    const std::ptrdiff_t lo = std::ptrdiff_t(schedule.colour_start[c]), hi = std::ptrdiff_t(schedule.colour_start[c + 1]);
    const int nt = threads::team_size(), id = threads::thread_id();
    const std::ptrdiff_t chunk = (hi - lo + nt - 1) / nt;
    const std::ptrdiff_t a = std::min(hi, lo + id * chunk), e = std::min(hi, a + chunk);
    bond_force_range(p, b, order, a, e);
#pragma omp barrier
  }
}

double bond_energy(const Particles& p, const Bonds& b) {
  double energy = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const BondStrain s = bond_strain(p, b, k);
    energy += 0.5 * (b.kn[k] * s.u_n * s.u_n + b.ks[k] * s.u_s * s.u_s + b.kr[k] * s.dpsi * s.dpsi);
  }
  return energy;
}

}  // namespace granlab::dem
