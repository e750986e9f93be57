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
  return bond_gradients(i, j, dx / d, dy / d, (p.r[i] + p.r[j]) / d, p.r[i], p.r[j]);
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

// The bonds of group g as a run of record slots: a small sample's one group in storage
// order (slot = bond index), a block's or the seam's in schedule order (slot = position
// within the group).
detail::RecordRun group_run(const BondSchedule& s, std::size_t g, double* rec) {
  if (s.blocks <= 1) return {nullptr, 0, s.order.size(), rec};
  const std::size_t lo = s.colour_start[s.group_start[g]], hi = s.colour_start[s.group_start[g + 1]];
  return {s.contiguous ? nullptr : s.order.data() + lo, lo, hi - lo, rec};
}

// Each particle's bond ends in the order the colours reach it (schedule position), as record
// slots: an i end is slot m of its run, a j end slot count + m.
void link_ends(BondSchedule& s, const Bonds& b, std::size_t n_particles) {
  const std::size_t nb = s.blocks, groups = nb > 1 ? nb + 1 : 1;
  s.block_particles = nb > 1 ? (n_particles + nb - 1) / nb : n_particles;
  s.ends_start.assign(n_particles + 1, 0);
  s.seam_start.assign(n_particles + 1, 0);
  auto each_end = [&](auto&& f) {
    for (std::size_t g = 0; g < groups; ++g) {
      const detail::RecordRun run = group_run(s, g, nullptr);
      const bool seam = nb > 1 && g == nb;
      const std::size_t q0 = nb > 1 ? run.k0 : 0;  // one group: all positions, slot = bond
      for (std::size_t q = q0; q < q0 + run.count; ++q) {
        const std::size_t k = s.order[q], m = nb > 1 ? q - q0 : k;
        f(seam, std::size_t(b.i[k]), std::uint32_t(m));
        f(seam, std::size_t(b.j[k]), std::uint32_t(run.count + m));
      }
    }
  };
  each_end([&](bool seam, std::size_t p, std::uint32_t) { ++(seam ? s.seam_start : s.ends_start)[p + 1]; });
  for (std::size_t p = 0; p < n_particles; ++p) s.ends_start[p + 1] += s.ends_start[p], s.seam_start[p + 1] += s.seam_start[p];
  s.ends.resize(s.ends_start.back());
  s.seam_ends.resize(s.seam_start.back());
  std::vector<std::uint32_t> next(s.ends_start.begin(), s.ends_start.end() - 1), next_seam(s.seam_start.begin(), s.seam_start.end() - 1);
  each_end([&](bool seam, std::size_t p, std::uint32_t slot) {
    if (seam)
      s.seam_ends[next_seam[p]++] = slot;
    else
      s.ends[next[p]++] = slot;
  });
}

// Adds to particles [lo, hi) the records of their bond ends in the schedule's order: their
// block's run, then the seam's (seam.rec null: none).
void add_records(const detail::BondArrays& a, const BondSchedule& s, std::size_t lo, std::size_t hi,
                 const detail::RecordRun& own, const detail::RecordRun& seam) {
  const std::uint32_t *__restrict es = s.ends_start.data(), *__restrict e = s.ends.data();
  const std::uint32_t *__restrict ss = s.seam_start.data(), *__restrict se = s.seam_ends.data();
  const double *__restrict X = own.X(), *__restrict Y = own.Y(), *__restrict T = own.T();
  const double *__restrict sX = seam.X(), *__restrict sY = seam.Y(), *__restrict sT = seam.T();
  for (std::size_t p = lo; p < hi; ++p) {
    double fx = a.fx[p], fy = a.fy[p], t = a.tq[p];
    std::uint32_t q = es[p];
    const std::uint32_t end = es[p + 1];
    // Four ends (a lattice disk's, most of a deposit's) without a loop branch per end.
    if (end - q == 4) {
      const std::uint32_t e0 = e[q], e1 = e[q + 1], e2 = e[q + 2], e3 = e[q + 3];
      fx = fx + X[e0] + X[e1] + X[e2] + X[e3];
      fy = fy + Y[e0] + Y[e1] + Y[e2] + Y[e3];
      t = t + T[e0] + T[e1] + T[e2] + T[e3];
      q = end;
    }
    for (; q < end; ++q) fx += X[e[q]], fy += Y[e[q]], t += T[e[q]];
    if (seam.rec)
      for (std::uint32_t q = ss[p]; q < ss[p + 1]; ++q) fx += sX[se[q]], fy += sY[se[q]], t += sT[se[q]];
    a.fx[p] = fx, a.fy[p] = fy, a.tq[p] = t;
  }
}

// The vector kernel: the records of a block's bonds (in that core's cache), then its
// particles' sums; the seam's records first, shared by the blocks. The buffers are ws's: the
// seam's, and one per thread that a block's records and packed particles reuse.
void records_in(const detail::BondArrays& a, const BondSchedule& s, std::size_t n_particles, const BlockDone* then,
                BondWorkspace& ws) {
  const std::size_t nb = s.blocks;
  detail::RecordRun seam{nullptr, 0, 0, nullptr};
  if (nb > 1) {
    seam = group_run(s, nb, nullptr);
    if (ws.seam().size() < 6 * seam.count) ws.seam().resize(6 * seam.count);
    seam.rec = ws.seam().data();
  }
  // A block's particles are packed first: its bonds then read one record per end.
  auto block = [&](std::size_t g, std::vector<double>& buffer) {
    detail::RecordRun run = group_run(s, g, nullptr);
    const std::size_t lo = g * s.block_particles, hi = std::min(n_particles, lo + s.block_particles);
    if (buffer.size() < 6 * run.count + 4 * (hi - lo)) buffer.resize(6 * run.count + 4 * (hi - lo));
    run.rec = buffer.data();
    double* packed = buffer.data() + 6 * run.count;
    detail::pack_particles_vector(a, lo, hi, packed);
    run.packed = packed, run.base = lo;
    detail::bond_records_vector(a, run, 0, run.count);
    add_records(a, s, lo, hi, run, seam);
    if (then) (*then)(lo, hi);
  };
  if (nb <= 1 || threads::in_parallel() || threads::max_threads() == 1) {
    ws.reserve_threads(1);
    if (nb > 1) detail::bond_records_vector(a, seam, 0, seam.count);
    for (std::size_t g = 0; g < nb; ++g) block(g, ws.thread(0));
    return;
  }
  // A team has at most max_threads() threads; each resizes only its own buffer.
  ws.reserve_threads(std::size_t(threads::max_threads()));
#pragma omp parallel
  {
    const std::size_t nt = std::size_t(threads::team_size()), id = std::size_t(threads::thread_id());
    const std::size_t chunk = (seam.count + nt - 1) / nt, lo = std::min(seam.count, id * chunk);
    detail::bond_records_vector(a, seam, lo, std::min(seam.count, lo + chunk));
    std::vector<double>& buffer = ws.thread(id);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t g = 0; g < nb; ++g) block(g, buffer);
  }
}

void add_bond_forces_by_records(const detail::BondArrays& a, const BondSchedule& s, std::size_t n_particles,
                                const BlockDone* then = nullptr) {
  BondWorkspace& shared = s.workspace;
  if (!shared.claim()) {
    BondWorkspace own;  // the schedule's workspace is in use by another thread: scratch of this call's own
    return records_in(a, s, n_particles, then, own);
  }
  // Released however the call ends (then() may throw).
  struct Release {
    BondWorkspace& ws;
    ~Release() { ws.release(); }
  } release{shared};
  records_in(a, s, n_particles, then, shared);
}

}  // namespace

BondSchedule colour_bonds(const Bonds& b, std::size_t n_particles, bool ends) {
  BondSchedule s = colour_groups(b, n_particles, 1, {});
  if (ends) link_ends(s, b, n_particles);
  return s;
}

std::size_t bond_block_count(std::size_t n_particles) {
  if (n_particles < kBlockFromParticles) return 1;
  return 2 * ((n_particles + 2 * kBlockParticles - 1) / (2 * kBlockParticles));
}

BondSchedule schedule_bonds(const Bonds& b, std::size_t n_particles, bool ends) {
  const std::size_t nb = bond_block_count(n_particles);
  if (nb == 1) return colour_bonds(b, n_particles, ends);
  const std::size_t size = (n_particles + nb - 1) / nb;
  std::vector<std::uint32_t> group(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t gi = std::size_t(b.i[k]) / size, gj = std::size_t(b.j[k]) / size;
    group[k] = std::uint32_t(gi == gj ? gi : nb);
  }
  BondSchedule s = colour_groups(b, n_particles, nb + 1, group);
  if (ends) link_ends(s, b, n_particles);
  return s;
}

std::size_t BondWorkspace::bytes() const {
  std::size_t n = seam_.capacity();
  for (const std::vector<double>& v : per_thread_) n += v.capacity();
  return n * sizeof(double);
}

const char* bond_kernel_target(BondKernel kernel) {
  return kernel == BondKernel::kScalar ? "scalar" : detail::bond_vector_target();
}

void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule, BondKernel kernel) {
  const detail::BondArrays a = detail::bond_arrays(p, b);
  if (kernel == BondKernel::kVector) return add_bond_forces_by_records(a, schedule, p.size());
  // The scalar loop: colour passes, each bond adding its forces to its particles.
  const std::uint32_t* order = schedule.contiguous ? nullptr : schedule.order.data();
  auto colour = [&](std::size_t c) {
    detail::bond_force_range(a, order, std::ptrdiff_t(schedule.colour_start[c]), std::ptrdiff_t(schedule.colour_start[c + 1]));
  };
  const std::size_t nc = schedule.colours();
  // Below kThreadedBonds a barrier per colour costs more than the colour's work.
  if (threads::in_parallel() || threads::max_threads() == 1 || b.size() <= kThreadedBonds) {
    for (std::size_t c = 0; c < nc; ++c) colour(c);
    return;
  }
  // One colour over the team: each thread a static chunk, in index order; a particle meets
  // one bond per colour, so its sum's order is the colours' on any number of threads.
#pragma omp parallel
  for (std::size_t c = 0; c < nc; ++c) {
    const std::ptrdiff_t lo = std::ptrdiff_t(schedule.colour_start[c]), hi = std::ptrdiff_t(schedule.colour_start[c + 1]);
    const int nt = threads::team_size(), id = threads::thread_id();
    const std::ptrdiff_t chunk = (hi - lo + nt - 1) / nt;
    const std::ptrdiff_t lo_t = std::min(hi, lo + id * chunk), hi_t = std::min(hi, lo_t + chunk);
    detail::bond_force_range(a, order, lo_t, hi_t);
#pragma omp barrier
  }
}

void add_bond_forces_then(Particles& p, Bonds& b, const BondSchedule& schedule, const BlockDone& then) {
  add_bond_forces_by_records(detail::bond_arrays(p, b), schedule, p.size(), &then);
}

double bond_energy(const Particles& p, const Bonds& b) {
  double energy = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    energy += bond_energy(bond_strain(p, b, k), b.kn[k], b.ks[k], b.kr[k]);
  }
  return energy;
}

void replace_bond_loads(Particles& p, Bonds& b, const std::vector<BondChange>& changes) {
  const detail::BondArrays a = detail::bond_arrays(p, b);
  for (const BondChange& c : changes) {
    const std::size_t k = c.bond;
    const double keep = b.broken[k] ? 0.0 : 1.0;
    // The pose at the current positions: the bond line has not turned since the forces.
    const BondLoad d =
        bond_load(detail::bond_pose(a, k), keep * b.kn[k] - c.kn, keep * b.ks[k] - c.ks, keep * b.kr[k] - c.kr);
    const int i = b.i[k], j = b.j[k];
    p.fx[j] += d.Fx, p.fy[j] += d.Fy, p.t[j] += d.Tj;
    p.fx[i] -= d.Fx, p.fy[i] -= d.Fy, p.t[i] += d.Ti;
  }
}

}  // namespace granlab::dem
