// The bond forces of a whole sample, their schedule over threads and their scratch: the law of
// dem/bond_law.h (docs/physics.md section 3) applied to every intact bond.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dem/bond_law.h"
#include "dem/state.h"

namespace granlab::dem {

// Independent runs of a sample up to these sizes go side by side on the threads, one run per
// thread (ensemble/ensemble.h), which gains more than threads inside a run of it; larger
// samples run one after another, each over the whole team (granlab run --plan says which a
// scene is). A single run uses the threads from kBlockFromParticles up (below).
constexpr std::size_t kThreadedBonds = 20000, kThreadedParticles = 50000;
inline bool runs_on_one_thread(std::size_t particles, std::size_t bonds) {
  return particles <= kThreadedParticles && bonds <= kThreadedBonds;
}

// Adds every intact bond's forces and torques to p.fx, p.fy, p.t and advances the
// unwrapped bond angles b.theta. Returns the total bond strain energy U.
double add_bond_forces(Particles& p, Bonds& b);

// Bond strain energy without touching forces (the angles must be current).
double bond_energy(const Particles& p, const Bonds& b);

// A bond whose stiffnesses changed (crack growth or a break), with the stiffnesses it had.
struct BondChange {
  std::size_t bond = 0;
  double kn = 0, ks = 0, kr = 0;
};
// Replaces each changed bond's load in p's forces, at the positions they were evaluated at,
// by its load with the stiffnesses it has now (zero for a broken one): the load is linear in
// the stiffnesses, so the difference is the load of the stiffness change (docs/physics.md
// section 5.5).
void replace_bond_loads(Particles& p, Bonds& b, const std::vector<BondChange>& changes);

// A colouring of the bonds: no two bonds of one colour share a particle, so each colour's
// bonds can add their forces in parallel without races, and every particle receives its
// bond forces in the same order whatever the thread count (bit-identical results).
//
// The colours come in groups. A small sample has one group, all its bonds. A large one is
// cut into particle blocks, runs of consecutive particle indices (along the Hilbert curve,
// dem/reorder.h, a compact patch of the sample): group g < blocks holds the bonds with both
// ends in block g, coloured among themselves, and the last group the bonds between blocks.
// The blocks share no particle, so each is one thread's work, colour after colour while its
// particles stay in that core's cache, with no barrier between colours; the bonds between
// blocks follow. A particle receives its block's colours in order, then the seam's.
//
// The vector kernel computes each bond's load once into records for its two ends and then
// adds, particle by particle, the records of its bond ends in the order the colours reach
// them: each particle's sum is the colour passes' sum, to the bit, with no force scattered.
//
// The vector kernel's scratch (the records of the bonds a thread is working on, its block's
// packed particles) lives in the schedule's workspace, one buffer per thread of the team, so
// that it is freed with the schedule: buffers kept by the OpenMP workers themselves
// (thread_local) would live as long as the runtime's thread pool, never be freed, and grow to
// the largest sample a process has run. Scratch is not state: a copied schedule starts with
// an empty workspace, and the results do not depend on what the buffers held.
class BondWorkspace {
 public:
  BondWorkspace() = default;
  BondWorkspace(const BondWorkspace&) {}
  BondWorkspace& operator=(const BondWorkspace&) { return *this; }
  std::vector<double>& seam() { return seam_; }
  // Thread t's buffer (t < the threads() given to reserve_threads).
  std::vector<double>& thread(std::size_t t) { return per_thread_[t]; }
  void reserve_threads(std::size_t n) {
    if (per_thread_.size() < n) per_thread_.resize(n);
  }
  // Claimed by one kernel call at a time; a call that finds it taken (the same schedule used
  // by two threads at once) works in a workspace of its own instead.
  bool claim() { return !busy_.exchange(true, std::memory_order_acquire); }
  void release() { busy_.store(false, std::memory_order_release); }
  std::size_t bytes() const;  // the buffers' capacity

 private:
  std::vector<double> seam_;
  std::vector<std::vector<double>> per_thread_;
  std::atomic<bool> busy_{false};
};

struct BondSchedule {
  std::vector<std::uint32_t> order;       // bond indices, colour by colour
  std::vector<std::size_t> colour_start;  // colour c is order[colour_start[c] .. colour_start[c+1])
  std::vector<std::size_t> group_start;   // group g is colours group_start[g] .. group_start[g+1]
  std::size_t blocks = 1;                 // groups 0 .. blocks-1; with blocks > 1 the seam follows
  std::size_t block_particles = 0;        // block g is particles [g, g + 1) times this
  bool contiguous = false;                // order is the identity (bonds stored colour by colour)
  // Particle p's bond ends in its sum's order, as record slots (dem/bond_force_scalar.h,
  // RecordRun) of its block's run: ends[ends_start[p] .. ends_start[p + 1]), then those of
  // the seam's run, seam_ends[seam_start[p] .. seam_start[p + 1]).
  std::vector<std::uint32_t> ends_start, ends, seam_start, seam_ends;
  std::size_t colours() const { return colour_start.empty() ? 0 : colour_start.size() - 1; }
  mutable BondWorkspace workspace;  // the vector kernel's scratch, not part of the schedule's value
};
// Greedy colouring in bond order (at most max degree + 1 colours: 4 for a square lattice),
// one group. Without `ends` the particles' lists of bond ends (which only the vector kernel
// reads) are left empty.
BondSchedule colour_bonds(const Bonds& b, std::size_t n_particles, bool ends = true);

// The particle blocks of a sample of n particles, decided from n alone (so that a resumed
// run has the schedule it had): one below kBlockFromParticles, else an even number of equal
// blocks of at most kBlockParticles (a block's particles and bonds, about 0.8 MB, fit one
// core's L2 cache).
constexpr std::size_t kBlockFromParticles = 8192, kBlockParticles = 4096;
std::size_t bond_block_count(std::size_t n_particles);

// The run's schedule: colour_bonds for one block; otherwise each block's inner bonds and
// then the seam, each group coloured greedily in bond order. Without `ends` as in
// colour_bonds (the memory order only needs the order).
BondSchedule schedule_bonds(const Bonds& b, std::size_t n_particles, bool ends = true);

// Which code computes the coloured bond forces: the scalar loop, or the vector kernel
// (Google Highway; AVX-512, AVX2 or SSE4 where the processor has them, 128-bit emulation on
// baseline x86-64), chosen at run time. Both give the same bits (dem/bond_kernel_vector.cc).
enum class BondKernel { kScalar, kVector };

// The instruction set a kernel runs on here: "scalar", or Highway's target name.
const char* bond_kernel_target(BondKernel kernel);

// The same forces as add_bond_forces, colour by colour. A blocked schedule runs its blocks
// over the OpenMP threads (one thread inside another parallel region); one group runs over
// the threads colour by colour above kThreadedBonds. Energy is not accumulated
// (bond_energy gives it).
void add_bond_forces(Particles& p, Bonds& b, const BondSchedule& schedule, BondKernel kernel = BondKernel::kVector);

// The vector kernel's forces, then then(lo, hi) on each block's particle range [lo, hi) as
// soon as their bond forces are complete, on the thread that computed them, while they are
// in its cache (the step loop advances them there: dem/simulation.cc). Blocks share no
// particle, so then() may change their state; it must not touch other particles.
using BlockDone = std::function<void(std::size_t lo, std::size_t hi)>;
void add_bond_forces_then(Particles& p, Bonds& b, const BondSchedule& schedule, const BlockDone& then);

}  // namespace granlab::dem
