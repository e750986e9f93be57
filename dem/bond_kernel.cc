#include "dem/bond_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/threads.h"
#include "dem/bond_force_scalar.h"
#include "dem/bond_kernel_vector.h"

namespace granlab::dem {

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

double add_bond_forces(Particles& p, Bonds& b) {
  detail::bond_force_range(detail::bond_arrays(p, b), nullptr, 0, std::ptrdiff_t(b.size()));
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

const char* bond_kernel_target(BondKernel kernel) {
  return kernel == BondKernel::kScalar ? "scalar" : detail::bond_vector_target();
}

void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule, BondKernel kernel) {
  const std::uint32_t* order = schedule.contiguous ? nullptr : schedule.order.data();
  const std::size_t nc = schedule.colours();
  const detail::BondArrays a = detail::bond_arrays(p, b);
  const auto range = kernel == BondKernel::kScalar ? detail::bond_force_range : detail::bond_force_range_vector;
  // Threads pay off above a few tens of thousands of bonds (a barrier per colour); below,
  // no parallel region is entered at all. Either way each colour runs in index order
  // within a thread's static chunk, and both kernels give every bond the same bits
  // wherever a vector starts, so the sums per particle do not depend on threads.
  if (b.size() <= kThreadedBonds) {
    for (std::size_t c = 0; c < nc; ++c)
      range(a, order, std::ptrdiff_t(schedule.colour_start[c]), std::ptrdiff_t(schedule.colour_start[c + 1]));
    return;
  }
#pragma omp parallel
  for (std::size_t c = 0; c < nc; ++c) {
    const std::ptrdiff_t lo = std::ptrdiff_t(schedule.colour_start[c]), hi = std::ptrdiff_t(schedule.colour_start[c + 1]);
    const int nt = threads::team_size(), id = threads::thread_id();
    const std::ptrdiff_t chunk = (hi - lo + nt - 1) / nt;
    const std::ptrdiff_t lo_t = std::min(hi, lo + id * chunk), hi_t = std::min(hi, lo_t + chunk);
    range(a, order, lo_t, hi_t);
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
