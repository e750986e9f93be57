// Small builders shared by the DEM tests.
#pragma once
#include <random>

#include "dem/sample.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem::testing {

inline World square_lattice(int rows, int cols, double R = 1e-3, double gap = 0.1e-3) {
  World w;
  build_lattice(w, {"square", rows, cols, gap}, R, 2650.0);
  bond_pairs_within(w, 1.5 * gap);
  return w;
}

inline World hex_lattice(int rows, int cols, double R = 1e-3, double gap = 0.1e-3) {
  World w;
  build_lattice(w, {"hexagonal", rows, cols, gap}, R, 2650.0);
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
