// Numerical stability under stress (run time against error, and where the run stays stable):
// the step across the stable limit, extreme but legal inputs, property tests over random
// lattices, and reproducibility across runs and thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/bond_kernel.h"
#include "core/errors.h"
#include "core/threads.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {


bool all_finite(const Particles& p) {
  for (std::size_t k = 0; k < p.size(); ++k)
    if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k]) || !std::isfinite(p.vx[k]) || !std::isfinite(p.w[k]))
      return false;
  return true;
}

}  // namespace

TEST(StabilitySweep, StableBelowTheLimitAndStoppedAbove) {
  for (double f : {0.5, 0.9, 0.98}) {
    World w = square_lattice(6, 6);
    randomise_velocities(w, 1e-3, 1.0, 3);
    EXPECT_NO_THROW(run_at(w, f, 50000)) << f;
    EXPECT_TRUE(all_finite(w.p)) << f;
  }
  for (double f : {1.02, 1.1, 1.5}) {
    World w = square_lattice(6, 6);
    randomise_velocities(w, 1e-3, 1.0, 3);
    EXPECT_THROW(run_at(w, f, 50000), granlab::UnstableError) << f;
  }
}

TEST(ExtremeInputs, BondPoissonRatioNearOneHalf) {
  World w;
  w.material.nu = 0.499;
  build_lattice(w, {LatticeKind::kSquare, 5, 5, 1e-4}, 1e-3, 2650);
  bond_pairs_within(w, 1.5e-4);
  randomise_velocities(w, 1e-3, 1.0, 1);
  run_at(w, 0.9, 20000);
  EXPECT_TRUE(all_finite(w.p));
}

TEST(ExtremeInputs, CrackAlmostAsWideAsTheBond) {
  World w;
  w.material.alpha = 0.5;
  w.material.beta = 0.4999;
  build_lattice(w, {LatticeKind::kSquare, 5, 5, 1e-4}, 1e-3, 2650);
  bond_pairs_within(w, 1.5e-4);
  EXPECT_GT(w.bonds.kn[0], 0.0);
  randomise_velocities(w, 1e-3, 1.0, 1);
  run_at(w, 0.9, 20000);
  EXPECT_TRUE(all_finite(w.p));
}

TEST(ExtremeInputs, NearlyTouchingDisksGiveVeryStiffButFiniteBonds) {
  World w;
  build_lattice(w, {LatticeKind::kSquare, 4, 4, 1e-9}, 1e-3, 2650);
  bond_pairs_within(w, 1.5e-9);
  // Bounded by the crack: K_n / E_b ~ 2 / theta_c (docs/physics.md section 2).
  EXPECT_NEAR(w.bonds.kn[0] / w.material.E_Pa * std::asin(w.material.beta) / 2.0, 1.0, 0.05);
  randomise_velocities(w, 1e-3, 1.0, 1);
  run_at(w, 0.9, 20000);
  EXPECT_TRUE(all_finite(w.p));
}

TEST(ExtremeInputs, RadiiRatioTen) {
  World w;
  w.p.add(0.0, 0.0, 1e-3, 2650);
  w.p.add(1e-3 + 10e-3 + 0.1e-3, 0.0, 10e-3, 2650);
  w.p.add(-(2e-3 + 0.1e-3), 0.0, 1e-3, 2650);
  add_bond(w, 0, 1);
  add_bond(w, 2, 0);
  randomise_velocities(w, 1e-3, 1.0, 2);
  const double px = w.p.m[0] * w.p.vx[0] + w.p.m[1] * w.p.vx[1] + w.p.m[2] * w.p.vx[2];
  run_at(w, 0.9, 100000);
  EXPECT_TRUE(all_finite(w.p));
  EXPECT_NEAR(w.p.m[0] * w.p.vx[0] + w.p.m[1] * w.p.vx[1] + w.p.m[2] * w.p.vx[2], px, 1e-12 * w.p.m[1] * 1e-3);
}

TEST(ExtremeInputs, AMillionStepsOfUndampedRinging) {
  World w = square_lattice(4, 4);
  randomise_velocities(w, 1e-3, 1.0, 5);
  const RunResult r = run_at(w, 0.5, 1000000, 10000);
  double dev = 0;
  for (double s : r.ledger.shadow) dev = std::max(dev, std::abs(s / r.ledger.shadow[0] - 1.0));
  EXPECT_LT(dev, 1e-5);  // no drift over 1e6 steps
}

TEST(ExtremeInputs, EveryBondBreakingAtOnce) {
  World w = square_lattice(5, 5);
  randomise_velocities(w, 1e-3, 1.0, 6);
  std::fill(w.bonds.broken.begin(), w.bonds.broken.end(), 1);
  const double ke0 = kinetic_energy(w.p);
  const StableStep st = stable_step(w.p, w.bonds);
  EXPECT_EQ(st.method, "no bonds");
  RunOptions o;
  o.dt_s = 1e-7;  // free flight: any step is exact
  o.steps = 1000;
  o.sample_every = 100;
  run(w, o, st);
  EXPECT_TRUE(all_finite(w.p));
  EXPECT_NEAR(kinetic_energy(w.p), ke0, 1e-12 * ke0);
}

TEST(Properties, RandomLatticesConserveMomentumAndBalanceTheLedger) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    World w = random_lattice(seed);
    double px0 = 0, py0 = 0;
    for (std::size_t k = 0; k < w.p.size(); ++k) {
      px0 += w.p.m[k] * w.p.vx[k];
      py0 += w.p.m[k] * w.p.vy[k];
    }
    const RunResult r = run_at(w, 0.5, 5000, 500);
    double px = 0, py = 0, scale = 0;
    for (std::size_t k = 0; k < w.p.size(); ++k) {
      px += w.p.m[k] * w.p.vx[k];
      py += w.p.m[k] * w.p.vy[k];
      scale += w.p.m[k] * 1e-3;
    }
    EXPECT_NEAR(px, px0, 1e-12 * scale) << seed;
    EXPECT_NEAR(py, py0, 1e-12 * scale) << seed;
    const double e0 = r.ledger.kinetic[0] + r.ledger.bond[0];
    for (std::size_t s = 0; s < r.ledger.kinetic.size(); ++s)
      EXPECT_LT(std::abs(r.ledger.balance_error(s)), 1e-6 * e0) << seed;
  }
}

TEST(Reproducibility, SameSceneTwiceIsBitIdentical) {
  World a = random_lattice(9), b = random_lattice(9);
  run_at(a, 0.5, 3000);
  run_at(b, 0.5, 3000);
  for (std::size_t k = 0; k < a.p.size(); ++k) {
    EXPECT_EQ(a.p.x[k], b.p.x[k]);
    EXPECT_EQ(a.p.w[k], b.p.w[k]);
  }
}

TEST(Reproducibility, OneAndTwoThreadsAreBitIdentical) {
  // Large enough for the threaded kernel (> 20000 bonds); the bond colouring gives every
  // particle its forces in the same order whatever the thread count.
  World a = square_lattice(110, 110);
  randomise_velocities(a, 1e-3, 1.0, 4);
  World b = a;
  ASSERT_GT(a.bonds.size(), 20000u);
  const StableStep st = stable_step(a.p, a.bonds);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = 50;
  o.sample_every = 50;
  // Without OpenMP both runs are serial (core/threads.h) and the test checks reproducibility.
  const int saved = granlab::threads::max_threads();
  granlab::threads::set_max_threads(1);
  run(a, o, st);
  granlab::threads::set_max_threads(2);
  run(b, o, st);
  granlab::threads::set_max_threads(saved);
  for (std::size_t k = 0; k < a.p.size(); ++k) {
    ASSERT_EQ(a.p.x[k], b.p.x[k]) << k;
    ASSERT_EQ(a.p.y[k], b.p.y[k]) << k;
    ASSERT_EQ(a.p.phi[k], b.p.phi[k]) << k;
  }
}

TEST(Reproducibility, SamplingDoesNotChangeTheTrajectoryToTheBit) {
  // A quiet step's last kick joins the next step's first pass (dem/simulation.cc); a run
  // sampled every step has no quiet step. Both end in the same state, to the bit, and the
  // sparse run's samples are the dense run's at the same steps.
  for (const bool large : {false, true}) {
    World a = large ? square_lattice(100, 100) : random_lattice(12, 14, 16);
    randomise_velocities(a, 1e-3, 1.0, 5);
    World b = a;
    const RunResult ra = run_at(a, 0.5, 301, 1), rb = run_at(b, 0.5, 301, 100);
    for (std::size_t k = 0; k < a.p.size(); ++k) {
      ASSERT_EQ(a.p.x[k], b.p.x[k]) << k;
      ASSERT_EQ(a.p.phi[k], b.p.phi[k]) << k;
      ASSERT_EQ(a.p.vx[k], b.p.vx[k]) << k;
      ASSERT_EQ(a.p.w[k], b.p.w[k]) << k;
    }
    ASSERT_EQ(rb.ledger.kinetic.size(), 4u);  // steps 0, 100, 200, 300
    for (std::size_t s = 0; s < rb.ledger.kinetic.size(); ++s)
      EXPECT_EQ(rb.ledger.kinetic[s], ra.ledger.kinetic[100 * s]) << s;
  }
}

TEST(Reproducibility, ColouredKernelMatchesTheSerialKernel) {
  World w = random_lattice(3, 12, 12);
  for (std::size_t k = 0; k < w.p.size(); ++k) w.p.x[k] += 1e-6 * std::sin(double(k));
  Particles p1 = w.p, p2 = w.p;
  Bonds b1 = w.bonds, b2 = w.bonds;
  add_bond_forces(p1, b1);
  add_bond_forces(p2, b2, colour_bonds(b2, p2.size()));
  double scale = 0;
  for (std::size_t k = 0; k < p1.size(); ++k) scale = std::max(scale, std::abs(p1.fx[k]));
  for (std::size_t k = 0; k < p1.size(); ++k) {
    EXPECT_NEAR(p1.fx[k], p2.fx[k], 1e-12 * scale);
    EXPECT_NEAR(p1.fy[k], p2.fy[k], 1e-12 * scale);
    EXPECT_NEAR(p1.t[k], p2.t[k], 1e-12 * scale * 1e-3);
  }
}

// The one list of what reads the state at a step's end: a step is quiet only when none of
// them is due, and a reaction probe (whose extremes are every step's) leaves no step quiet.
TEST(StepNeeds, QuietOnlyWhenNothingReadsTheState) {
  RunOptions o;
  o.steps = 100;
  o.sample_every = 10;
  o.energy_check_every = 64;
  RunPlan plan;
  EXPECT_FALSE(step_needs(o, plan, 7).any());
  EXPECT_TRUE(step_needs(o, plan, 10).sample);
  EXPECT_TRUE(step_needs(o, plan, 10).energy);  // the ledger is checked at every sample
  EXPECT_TRUE(step_needs(o, plan, 64).energy);
  EXPECT_FALSE(step_needs(o, plan, 64).sample);
  EXPECT_TRUE(step_needs(o, plan, 100).energy);  // the last step's state is the result
  o.frame_every = 3;
  EXPECT_FALSE(step_needs(o, plan, 3).frame);  // no frame writer: nothing to write
  o.frame = [](const World&, std::size_t) {};
  EXPECT_TRUE(step_needs(o, plan, 3).frame);
  plan.reaction_probe = true;
  for (std::size_t s = 1; s <= o.steps; ++s) EXPECT_TRUE(step_needs(o, plan, s).any()) << s;
}
