#include "dem/scene/size_estimate.h"

#include <algorithm>

#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem {

namespace {

constexpr double kParticleBytes = 15 * 8 + 4;      // Particles: 15 arrays of double, a group index
constexpr double kBondBytes = 11 * 8 + 2 * 4 + 1;  // Bonds: 11 arrays of double, i, j, broken
constexpr double kHistoryColumns = 1 + 9 + 2;      // time, the ledger's terms, the reaction
constexpr double kSecondsPerParticleStep = 80e-9;  // measured on one thread (docs/results.md)
constexpr double kBaseBytes = 20.0 * (1 << 20);    // the program, its libraries, HDF5

// The stable step's linearised stiffness (3 unknowns per particle, a 3 x 3 block per particle
// and four per bond) as triplets (16 bytes) and compressed (12 bytes), and its eigen-solver;
// above kBasisFreeAboveDofs no matrix and no basis: per dof three Lanczos vectors, a scale
// and a Gershgorin row sum, per particle its 3 x 3 block, per bond 24 bytes of geometry.
double stable_step_bytes(double particles, double bonds) {
  const double n = 3 * particles, nnz = 9 * particles + 36 * bonds;
  if (n > double(kBasisFreeAboveDofs)) return 8 * (5 * n + 9 * particles + 3 * bonds);
  const double solver = n <= 1800 ? 3 * n * n * 8 : 151 * n * 8;
  return nnz * (16 + 12) + solver;
}

}  // namespace

SetupEstimate estimate_setup(const Scene& sc) {
  SetupEstimate e;
  if (sc.source == Source::kLattice) {
    e.particles = double(sc.lattice.rows) * double(sc.lattice.columns);
    e.bonds = (sc.lattice.kind == LatticeKind::kHexagonal ? 3.0 : 2.0) * e.particles;
  } else {
    // A disk packing has a mean coordination below 6: at most 3 bonds per particle.
    e.particles = double(sc.deposit.count);
    e.bonds = 3.0 * e.particles;
  }
  e.bytes = kBaseBytes + e.particles * kParticleBytes + e.bonds * kBondBytes + stable_step_bytes(e.particles, e.bonds);
  return e;
}

RunEstimate estimate_run(const World& w, const RunOptions& o) {
  RunEstimate e;
  const double n = double(w.p.size()), b = double(w.bonds.size());
  e.steps = double(o.steps);
  e.samples = e.steps / double(std::max<std::size_t>(1, o.sample_every)) + 2;
  const double columns = kHistoryColumns + double(o.region_probe.regions.size());
  e.bytes = kBaseBytes + 2 * (n * kParticleBytes + b * kBondBytes) + e.samples * columns * 8;
  e.seconds_one_thread = e.steps * n * kSecondsPerParticleStep;
  return e;
}

void check_setup(const SetupEstimate& e, const SizeLimits& limits, const std::string& source) {
  check_memory(e.bytes, describe(e) + " to build the sample and find its stable step", limits, source + ": the sample",
               "make the sample smaller");
}

void check_run(const RunEstimate& e, const SizeLimits& limits, const std::string& source) {
  check_memory(e.bytes, describe(e), limits, source, "sample less often (time.sample_every)");
}

std::string describe(const SetupEstimate& e) {
  return count_text(e.particles) + " particles, up to " + count_text(e.bonds) + " bonds, about " + memory_text(e.bytes);
}

std::string describe(const RunEstimate& e) {
  return count_text(e.steps) + " steps (" + count_text(e.samples) + " samples), about " + memory_text(e.bytes) +
         " and " + count_text(e.seconds_one_thread) + " s on one thread";
}

}  // namespace granlab::dem
