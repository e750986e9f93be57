// Conservation laws of the undamped bonded network under velocity Verlet
// (docs/physics.md sections 3 and 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

struct Momentum {
  double px = 0, py = 0, L = 0;
};
Momentum momentum(const Particles& p) {
  Momentum m;
  for (std::size_t k = 0; k < p.size(); ++k) {
    m.px += p.m[k] * p.vx[k];
    m.py += p.m[k] * p.vy[k];
    m.L += p.m[k] * (p.x[k] * p.vy[k] - p.y[k] * p.vx[k]) + p.I[k] * p.w[k];
  }
  return m;
}

RunResult run_for(World& w, double fraction, std::size_t steps, std::size_t sample_every = 100) {
  return run_at(w, fraction, steps, sample_every);
}

double max_rel_dev(const std::vector<double>& v) {
  const double ref = v.front();
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x - ref));
  return m / std::abs(ref);
}

}  // namespace

TEST(Conservation, FreeClusterKeepsLinearAndAngularMomentumToRoundOff) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    World w = hex_lattice(6, 7);
    randomise_velocities(w, 0.05, 50.0, seed);
    const Momentum before = momentum(w.p);
    run_for(w, 0.5, 5000, 1000);
    const Momentum after = momentum(w.p);
    // Scales: total |p| and |L| of the random state; round-off over 5000 steps.
    double ps = 0, ls = 0;
    for (std::size_t k = 0; k < w.p.size(); ++k) {
      ps += w.p.m[k] * (std::abs(w.p.vx[k]) + std::abs(w.p.vy[k]));
      ls += w.p.m[k] * 0.02 * 0.05 + w.p.I[k] * 50.0;
    }
    EXPECT_NEAR(after.px, before.px, 1e-12 * ps) << seed;
    EXPECT_NEAR(after.py, before.py, 1e-12 * ps) << seed;
    EXPECT_NEAR(after.L, before.L, 1e-11 * ls) << seed;
  }
}

TEST(Conservation, ShadowEnergyIsConservedOver1e5StepsAtHalfTheStableStep) {
  World w = square_lattice(8, 8);
  randomise_velocities(w, 1e-3, 1.0, 7);
  const RunResult r = run_for(w, 0.5, 100000, 100);
  // H_shadow = T + U - dt^2/8 sum(|F|^2/m + T^2/I) is conserved exactly by Verlet for a
  // linear system; the co-rotational bond is nonlinear only at second order in the strain.
  EXPECT_LT(max_rel_dev(r.ledger.shadow), 1e-5);
}

TEST(Conservation, PlainEnergyHasNoDriftAndItsSwingScalesAsDtSquared) {
  double swing[2];
  for (int h = 0; h < 2; ++h) {
    World w = square_lattice(8, 8);
    randomise_velocities(w, 1e-3, 1.0, 7);
    const double fraction = h == 0 ? 0.2 : 0.1;
    const std::size_t steps = h == 0 ? 50000 : 100000;  // the same physical time
    const RunResult r = run_for(w, fraction, steps, 10 * (h + 1));
    std::vector<double> E(r.ledger.kinetic.size());
    for (std::size_t k = 0; k < E.size(); ++k) E[k] = r.ledger.kinetic[k] + r.ledger.bond[k];
    const std::size_t n = E.size(), q = n / 10;
    double first = 0, last = 0;
    for (std::size_t k = 0; k < q; ++k) {
      first += E[k] / double(q);
      last += E[n - q + k] / double(q);
    }
    swing[h] = max_rel_dev(E);
    // No drift: the mean of the first and last tenths agree far inside the swing.
    EXPECT_LT(std::abs(last - first) / E[0], 0.05 * swing[h]) << fraction;
  }
  // Halving the step quarters the swing, within 10 %.
  EXPECT_NEAR(swing[0] / swing[1], 4.0, 0.4);
}

TEST(Stability, BoundedAt098AndStoppedAt105OfTheStableStep) {
  {
    World w = square_lattice(8, 8);
    randomise_velocities(w, 1e-3, 1.0, 11);
    const RunResult r = run_for(w, 0.98, 100000, 1000);
    double emax = 0;
    for (std::size_t k = 0; k < r.ledger.kinetic.size(); ++k) emax = std::max(emax, r.ledger.kinetic[k] + r.ledger.bond[k]);
    // Bounded: the plain energy never exceeds a few times its start (Verlet's swing near the
    // limit is large but finite).
    EXPECT_LT(emax, 10.0 * (r.ledger.kinetic[0] + r.ledger.bond[0]));
  }
  {
    World w = square_lattice(8, 8);
    randomise_velocities(w, 1e-3, 1.0, 11);
    EXPECT_THROW(run_for(w, 1.05, 100000, 1000), granlab::UnstableError);
  }
}

TEST(Stability, DenseAndLanczosStepsAgree) {
  // The Lanczos path (large systems) against the exact dense eigenvalue on a system small
  // enough for both; its residual bound keeps it on the safe side (not below the exact).
  World w = square_lattice(20, 25);  // 1500 dof: dense path
  const StableStep exact = stable_step(w.p, w.bonds);
  EXPECT_EQ(exact.method.rfind("dense", 0), 0u);
  World big = square_lattice(20, 40);  // 2400 dof: Lanczos path
  const StableStep lz = stable_step(big.p, big.bonds);
  EXPECT_NE(lz.method.find("Lanczos"), std::string::npos);
  // Both lattices have the same local structure: omega_max agrees within 1 %.
  EXPECT_NEAR(lz.omega_max / exact.omega_max, 1.0, 0.01);
  EXPECT_GE(lz.omega_max, lz.omega_lower);
  EXPECT_LE(lz.omega_max, lz.omega_gershgorin * (1 + 1e-12));
}

TEST(Conservation, EnergyLedgerBalancesWithDriveDampingAndGravity) {
  // A lattice under gravity, its bottom row fixed, its top row pulled up, local damping on:
  // the shadow-energy balance closes to the co-rotational bond's small nonlinearity.
  World w = square_lattice(10, 12);
  Group bottom{"bottom", {}}, top{"top", {}};
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    if (w.p.y[k] < 1.5e-3) bottom.members.push_back(int(k));
    if (w.p.y[k] > w.p.y.back() - 0.5e-3) top.members.push_back(int(k));
  }
  w.groups = {bottom, top};
  w.drives = {{0, 0.0, 0.0}, {1, 0.0, 0.05, 2e-5}};
  w.gravity = true;
  w.gy_m_s2 = -9.81e3;  // strong enough to matter against the bonds over this short run
  w.local_damping = 0.3;
  const StableStep st = stable_step(w.p, w.bonds);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = 4000;
  o.sample_every = 100;
  const RunResult r = run(w, o, st);
  const Ledger& l = r.ledger;
  const std::size_t k = l.kinetic.size() - 1;
  ASSERT_GT(l.drive_work[k], 0.0);
  ASSERT_GT(l.damping[k], 0.0);
  // Every term is of the order of the drive's work; the balance must close to 1e-6 of it.
  for (std::size_t s = 0; s <= k; ++s) EXPECT_LT(std::abs(l.balance_error(s)), 1e-6 * l.drive_work[k]) << s;
}
