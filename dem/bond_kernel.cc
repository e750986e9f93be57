#include "dem/bond_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

namespace granlab::dem {

namespace {
// Wraps an angle increment into (-pi, pi]: the bond line turns far less than pi per step.
inline double wrap(double a) {
  if (a > M_PI) return a - 2.0 * M_PI;
  if (a <= -M_PI) return a + 2.0 * M_PI;
  return a;
}
// The angle the bond line turned through since the last evaluation, from the old and new
// unit directions: atan2(cross, dot). The line turns by far less than 0.05 rad per step,
// where atan(z) = z - z^3/3 + z^5/5 - z^7/7 + z^9/9 is exact to 1e-15 relative; larger turns
// (a free spinning cluster at a big step) take the library call.
inline double turn(double ux, double uy, double nx, double ny) {
  const double cross = ux * ny - uy * nx, dot = ux * nx + uy * ny;
  if (dot > 0.0 && std::abs(cross) < 0.05 * dot) {
    const double z = cross / dot, z2 = z * z;
    return z * (1.0 - z2 * (1.0 / 3 - z2 * (1.0 / 5 - z2 * (1.0 / 7 - z2 * (1.0 / 9)))));
  }
  return std::atan2(cross, dot);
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
// means the bonds lo..hi themselves.
inline void bond_force_range(Particles& p, Bonds& b, const std::uint32_t* order, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict phi = p.phi.data();
  const double* __restrict r = p.r.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict tq = p.t.data();
  for (std::ptrdiff_t q = lo; q < hi; ++q) {
    const std::size_t k = order ? order[q] : std::size_t(q);
    if (b.broken[k]) continue;
    const int i = b.i[k], j = b.j[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d;
    const double theta = b.theta[k] + turn(b.ux[k], b.uy[k], nx, ny);
    b.theta[k] = theta;
    b.ux[k] = nx;
    b.uy[k] = ny;
    const double rs = r[i] + r[j];
    const double u_n = d - b.d0[k];
    const double u_s = rs * (theta - b.theta0[k]) - (r[i] * phi[i] + r[j] * phi[j]);
    const double dpsi = phi[j] - phi[i];
    const double fn = -b.kn[k] * u_n;
    const double ft = -b.ks[k] * u_s * rs / d;
    const double Fx = fn * nx - ft * ny, Fy = fn * ny + ft * nx;
    fx[j] += Fx;
    fy[j] += Fy;
    fx[i] -= Fx;
    fy[i] -= Fy;
    const double ts = b.ks[k] * u_s, tr = b.kr[k] * dpsi;
    tq[i] += ts * r[i] + tr;
    tq[j] += ts * r[j] - tr;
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
  return s;
}

void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule) {
  const std::uint32_t* order = schedule.order.data();
  const std::size_t nc = schedule.colours();
  // Threads pay off above a few tens of thousands of bonds (a barrier per colour); below,
  // no parallel region is entered at all. Either way each colour runs in index order
  // within a thread's static chunk, so the sums per particle do not depend on threads.
  if (b.size() <= 20000) {
    for (std::size_t c = 0; c < nc; ++c)
      bond_force_range(p, b, order, std::ptrdiff_t(schedule.colour_start[c]), std::ptrdiff_t(schedule.colour_start[c + 1]));
    return;
  }
#pragma omp parallel
  for (std::size_t c = 0; c < nc; ++c) {
    const std::ptrdiff_t lo = std::ptrdiff_t(schedule.colour_start[c]), hi = std::ptrdiff_t(schedule.colour_start[c + 1]);
    const int nt = omp_get_num_threads(), id = omp_get_thread_num();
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
