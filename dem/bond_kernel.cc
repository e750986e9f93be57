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

namespace {

// Greedy colouring of the bonds in bond order, group by group: a bond takes the lowest
// colour that none of its particles' earlier bonds of the same group took. used[k] holds a
// bit per colour already taken at particle k (64 colours are plenty: a disk has at most six
// neighbours in contact range of a bonding gap); the groups of a bond's two particles are
// the same, so one set of bits serves each group. The bonds are then sorted by (group,
// colour), stably.
BondSchedule colour_groups(const Bonds& b, std::size_t n_particles, std::size_t n_groups,
                           const std::vector<std::uint32_t>& group) {
  std::vector<std::uint64_t> used_inner(n_particles, 0), used_seam(n_groups > 1 ? n_particles : 0, 0);
  std::vector<int> colour(b.size());
  std::vector<int> n_colours(n_groups, 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    const bool seam = n_groups > 1 && group[k] == n_groups - 1;
    std::vector<std::uint64_t>& used = seam ? used_seam : used_inner;
    const std::uint64_t taken = used[b.i[k]] | used[b.j[k]];
    int c = 0;
    while (c < 64 && (taken >> c & 1u)) ++c;
    if (c == 64) throw std::runtime_error("bond colouring: a particle has more than 64 bonds");
    colour[k] = c;
    used[b.i[k]] |= std::uint64_t(1) << c;
    used[b.j[k]] |= std::uint64_t(1) << c;
    int& nc = n_colours[n_groups > 1 ? group[k] : 0];
    nc = std::max(nc, c + 1);
  }
  BondSchedule s;
  s.group_start.assign(n_groups + 1, 0);
  for (std::size_t g = 0; g < n_groups; ++g) s.group_start[g + 1] = s.group_start[g] + std::size_t(n_colours[g]);
  auto slot = [&](std::size_t k) { return s.group_start[n_groups > 1 ? group[k] : 0] + std::size_t(colour[k]); };
  s.colour_start.assign(s.group_start.back() + 1, 0);
  for (std::size_t k = 0; k < b.size(); ++k) ++s.colour_start[slot(k) + 1];
  for (std::size_t c = 0; c + 1 < s.colour_start.size(); ++c) s.colour_start[c + 1] += s.colour_start[c];
  s.order.resize(b.size());
  std::vector<std::size_t> next(s.colour_start.begin(), s.colour_start.end() - 1);
  for (std::size_t k = 0; k < b.size(); ++k) s.order[next[slot(k)]++] = std::uint32_t(k);
  s.contiguous = true;
  for (std::size_t q = 0; q < s.order.size() && s.contiguous; ++q) s.contiguous = s.order[q] == q;
  s.blocks = n_groups > 1 ? n_groups - 1 : 1;
  return s;
}

}  // namespace

BondSchedule colour_bonds(const Bonds& b, std::size_t n_particles) { return colour_groups(b, n_particles, 1, {}); }

std::size_t bond_block_count(std::size_t n_particles, std::size_t block_particles) {
  if (n_particles < kBlockFromParticles || block_particles == 0) return 1;
  const std::size_t pairs = (n_particles + 2 * block_particles - 1) / (2 * block_particles);
  return 2 * std::max<std::size_t>(1, pairs);
}

BondSchedule schedule_bonds(const Bonds& b, std::size_t n_particles, std::size_t block_particles) {
  const std::size_t nb = bond_block_count(n_particles, block_particles);
  if (nb == 1) return colour_bonds(b, n_particles);
  const std::size_t size = (n_particles + nb - 1) / nb;
  std::vector<std::uint32_t> group(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t gi = std::size_t(b.i[k]) / size, gj = std::size_t(b.j[k]) / size;
    group[k] = std::uint32_t(gi == gj ? gi : nb);
  }
  return colour_groups(b, n_particles, nb + 1, group);
}

const char* bond_kernel_target(BondKernel kernel) {
  return kernel == BondKernel::kScalar ? "scalar" : detail::bond_vector_target();
}

void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule, BondKernel kernel) {
  const std::uint32_t* order = schedule.contiguous ? nullptr : schedule.order.data();
  const detail::BondArrays a = detail::bond_arrays(p, b);
  const auto range = kernel == BondKernel::kScalar ? detail::bond_force_range : detail::bond_force_range_vector;
  auto colour = [&](std::size_t c) {
    range(a, order, std::ptrdiff_t(schedule.colour_start[c]), std::ptrdiff_t(schedule.colour_start[c + 1]));
  };
  // One colour over the team: each thread a static chunk, in index order. Both kernels give
  // every bond the same bits wherever a vector starts, so the sums per particle do not
  // depend on the threads.
  auto colour_over_team = [&](std::size_t c) {
    const std::ptrdiff_t lo = std::ptrdiff_t(schedule.colour_start[c]), hi = std::ptrdiff_t(schedule.colour_start[c + 1]);
    const int nt = threads::team_size(), id = threads::thread_id();
    const std::ptrdiff_t chunk = (hi - lo + nt - 1) / nt;
    const std::ptrdiff_t lo_t = std::min(hi, lo + id * chunk), hi_t = std::min(hi, lo_t + chunk);
    range(a, order, lo_t, hi_t);
  };
  const std::size_t nc = schedule.colours();
  const bool alone = threads::in_parallel() || threads::max_threads() == 1;
  if (schedule.blocks <= 1) {
    // Below kThreadedBonds a barrier per colour costs more than the colour's work.
    if (alone || b.size() <= kThreadedBonds) {
      for (std::size_t c = 0; c < nc; ++c) colour(c);
      return;
    }
#pragma omp parallel
    for (std::size_t c = 0; c < nc; ++c) {
      colour_over_team(c);
#pragma omp barrier
    }
    return;
  }
  // Blocks, then the seam: the same order of sums per particle on any number of threads.
  const std::size_t nb = schedule.blocks, seam_lo = schedule.group_start[nb], seam_hi = schedule.group_start[nb + 1];
  if (alone) {
    for (std::size_t c = 0; c < nc; ++c) colour(c);
    return;
  }
  const bool seam_over_team = schedule.colour_start[seam_hi] - schedule.colour_start[seam_lo] > kThreadedBonds;
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::size_t g = 0; g < nb; ++g)
      for (std::size_t c = schedule.group_start[g]; c < schedule.group_start[g + 1]; ++c) colour(c);
    if (seam_over_team) {
      for (std::size_t c = seam_lo; c < seam_hi; ++c) {
        colour_over_team(c);
#pragma omp barrier
      }
    } else {
#pragma omp single
      for (std::size_t c = seam_lo; c < seam_hi; ++c) colour(c);
    }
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
