// Small builders shared by the DEM tests.
#pragma once
#include <random>

#include "dem/scene/sample.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem::testing {

inline World square_lattice(int rows, int cols, double R = 1e-3, double gap = 0.1e-3) {
  World w;
  build_lattice(w, {granlab::dem::LatticeKind::kSquare, rows, cols, gap}, R, 2650.0);
  bond_pairs_within(w, 1.5 * gap);
  return w;
}

inline World hex_lattice(int rows, int cols, double R = 1e-3, double gap = 0.1e-3) {
  World w;
  build_lattice(w, {granlab::dem::LatticeKind::kHexagonal, rows, cols, gap}, R, 2650.0);
  bond_pairs_within(w, 1.5 * gap);
  return w;
}

inline void randomise_velocities(World& w, double v, double spin, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    w.p.vx[k] = v * nd(rng);
    w.p.vy[k] = v * nd(rng);
    w.p.w[k] = spin * nd(rng);
  }
}

// A square lattice with random positions (up to 10 % of the gap) and radii (+-10 %) before
// bonding, so that every bond differs.
inline World random_lattice(unsigned seed, int rows = 7, int cols = 9) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  World w;
  const double R = 1e-3, gap = 0.3e-3, s = 2.2e-3 + gap;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      w.p.add(c * s + 0.1 * gap * u(rng), r * s + 0.1 * gap * u(rng), R * (1.0 + 0.1 * u(rng)), 2650.0);
  bond_pairs_within(w, 0.8e-3);
  randomise_velocities(w, 1e-3, 1.0, seed + 100);
  return w;
}

// Runs w at `fraction` of its stable step.
inline RunResult run_at(World& w, double fraction, std::size_t steps, std::size_t sample_every = 1000) {
  const StableStep st = stable_step(w.p, w.bonds);
  RunOptions o;
  o.dt_s = fraction * st.dt_stable_s;
  o.steps = steps;
  o.sample_every = sample_every;
  return run(w, o, st);
}

}  // namespace granlab::dem::testing
