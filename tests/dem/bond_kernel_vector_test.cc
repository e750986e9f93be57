// The vector bond kernel on every instruction set Highway compiled it for and this
// processor runs (hwy::TestWithParamTarget sets each in turn): the scalar kernel's forces to
// the last bit, energy and momentum conserved over a run, one and two threads identical.
#include <gtest/gtest.h>
#include <hwy/tests/hwy_gtest.h>

#include <cmath>
#include <string>

#include "core/threads.h"
#include "dem/bond_kernel.h"
#include "dem/integrator_vector.h"
#include "dem/reorder.h"
#include "test_util.h"

// Before the using-directives below: Highway's macro names ::testing unqualified.
class VectorKernel : public hwy::TestWithParamTarget {};
HWY_TARGET_INSTANTIATE_TEST_SUITE_P(VectorKernel);

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

// A random lattice, moved and turned so that every bond carries all three strains; with
// `special`, a few bonds broken and a few turned far (the atan2 branch), so that vectors
// take both of their exits to the scalar law.
World strained_lattice(unsigned seed, int rows, int cols, bool special) {
  World w = random_lattice(seed, rows, cols);
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    w.p.x[k] += 2e-5 * std::sin(double(k));
    w.p.y[k] += 2e-5 * std::cos(1.3 * double(k));
    w.p.phi[k] = 1e-3 * std::sin(0.7 * double(k));
  }
  if (!special) return w;
  for (std::size_t k = 0; k < w.bonds.size(); k += 61) w.bonds.broken[k] = 1;
  for (std::size_t k = 5; k < w.bonds.size(); k += 97) w.bonds.ux[k] = -w.bonds.ux[k];
  return w;
}

void expect_same_bits(const World& a, const World& b) {
  for (std::size_t k = 0; k < a.p.size(); ++k) {
    ASSERT_EQ(a.p.fx[k], b.p.fx[k]) << k;
    ASSERT_EQ(a.p.fy[k], b.p.fy[k]) << k;
    ASSERT_EQ(a.p.t[k], b.p.t[k]) << k;
  }
  for (std::size_t k = 0; k < a.bonds.size(); ++k) {
    ASSERT_EQ(a.bonds.theta[k], b.bonds.theta[k]) << k;
    ASSERT_EQ(a.bonds.ux[k], b.bonds.ux[k]) << k;
    ASSERT_EQ(a.bonds.uy[k], b.bonds.uy[k]) << k;
  }
}

}  // namespace

TEST_P(VectorKernel, RunsOnTheTargetItWasGiven) {
  EXPECT_EQ(std::string(bond_kernel_target(BondKernel::kVector)), hwy::TargetName(GetParam()));
}

TEST_P(VectorKernel, ForcesAreTheScalarKernelsBitForBit) {
  for (const int variant : {0, 1, 2, 3}) {
    const bool hilbert = variant & 1, special = variant & 2;  // contiguous bond arrays; scalar exits
    World s = strained_lattice(5, 23, 31, special);
    if (hilbert) reorder_world(s, hilbert_order(s.p));
    World v = s;
    const BondSchedule sched = colour_bonds(s.bonds, s.p.size());
    ASSERT_EQ(sched.contiguous, hilbert);
    for (int pass = 0; pass < 3; ++pass) {  // later passes turn from the stored directions
      add_bond_forces(s.p, s.bonds, sched, BondKernel::kScalar);
      add_bond_forces(v.p, v.bonds, sched, BondKernel::kVector);
      expect_same_bits(s, v);
      for (World* w : {&s, &v})
        for (std::size_t k = 0; k < w->p.size(); ++k) w->p.x[k] += 1e-6 * std::cos(double(k + pass));
    }
  }
}

TEST_P(VectorKernel, OneAndTwoThreadsAreBitIdentical) {
  World a = strained_lattice(6, 110, 110, true);
  ASSERT_GT(a.bonds.size(), 20000u);  // the threaded branch
  World b = a;
  const BondSchedule sched = colour_bonds(a.bonds, a.p.size());
  const int saved = granlab::threads::max_threads();
  granlab::threads::set_max_threads(1);
  add_bond_forces(a.p, a.bonds, sched);
  granlab::threads::set_max_threads(2);
  add_bond_forces(b.p, b.bonds, sched);
  granlab::threads::set_max_threads(saved);
  expect_same_bits(a, b);
}

TEST_P(VectorKernel, BlockedScheduleIsBitIdenticalAcrossKernelsAndThreads) {
  // Particle blocks run on the threads with no barrier between their colours; the scalar
  // loop, the vector kernel on one and on two threads, and the kernel called inside another
  // parallel region (an ensemble's run: then on its own thread) give the same bits.
  World base = strained_lattice(7, 100, 110, true);
  reorder_world(base, hilbert_order(base.p));
  const BondSchedule sched = schedule_bonds(base.bonds, base.p.size());
  ASSERT_GT(sched.blocks, 1u);
  ASSERT_TRUE(sched.contiguous);
  const int saved = granlab::threads::max_threads();
  World scalar = base, one = base, two = base, nested = base;
  granlab::threads::set_max_threads(1);
  add_bond_forces(scalar.p, scalar.bonds, sched, BondKernel::kScalar);
  add_bond_forces(one.p, one.bonds, sched);
  granlab::threads::set_max_threads(2);
  add_bond_forces(two.p, two.bonds, sched);
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    add_bond_forces(nested.p, nested.bonds, sched);
  }
  granlab::threads::set_max_threads(saved);
  expect_same_bits(scalar, one);
  expect_same_bits(one, two);
  expect_same_bits(one, nested);
}

TEST_P(VectorKernel, VerletPassesAreTheScalarLoopsBitForBit) {
  // The kick-drift-clear, the kick and the double kick on vectors against the scalar Verlet loop
  // (docs/physics.md section 5.5), over a range that leaves a remainder on every width.
  const std::size_t n = 1003;
  std::vector<double> in[11];
  for (int q = 0; q < 11; ++q) {
    in[q].resize(n);
    for (std::size_t k = 0; k < n; ++k) in[q][k] = std::sin(0.37 * double(k) + q) * std::pow(10.0, q % 4 - 2);
  }
  auto arrays = [](std::vector<double>* v) {
    return granlab::dem::detail::VerletArrays{v[0].data(), v[1].data(), v[2].data(), v[3].data(),
                                              v[4].data(), v[5].data(), v[6].data(), v[7].data(),
                                              v[8].data(), v[9].data(), v[10].data()};
  };
  const double dt = 3.7e-8;
  for (const int pass : {0, 1, 2}) {  // kick-drift-clear, kick, kick-kick-drift-clear
    const bool drift = pass != 1;
    std::vector<double> ref[11], vec[11];
    for (int q = 0; q < 11; ++q) ref[q] = vec[q] = in[q];
    std::vector<double>*r = ref;
    for (std::size_t k = 3; k < n; ++k) {
      for (int kick = 0; kick < (pass == 2 ? 2 : 1); ++kick) {
        r[3][k] += 0.5 * dt * r[6][k] * r[9][k];
        r[4][k] += 0.5 * dt * r[7][k] * r[9][k];
        r[5][k] += 0.5 * dt * r[8][k] * r[10][k];
      }
      if (!drift) continue;
      r[6][k] = r[7][k] = r[8][k] = 0.0;
      r[0][k] += dt * r[3][k];
      r[1][k] += dt * r[4][k];
      r[2][k] += dt * r[5][k];
    }
    if (pass == 0) granlab::dem::detail::kick_drift_clear_vector(arrays(vec), dt, 3, n);
    if (pass == 1) granlab::dem::detail::kick_vector(arrays(vec), dt, 3, n);
    if (pass == 2) granlab::dem::detail::kick_kick_drift_clear_vector(arrays(vec), dt, 3, n);
    for (int q = 0; q < 9; ++q)
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(vec[q][k], ref[q][k]) << pass << " " << q << " " << k;
  }
}

TEST_P(VectorKernel, RunConservesMomentumAndBalancesTheLedger) {
  World w = random_lattice(8, 20, 24);  // 480 disks, random velocities and spins
  double px0 = 0, py0 = 0, scale = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k) px0 += w.p.m[k] * w.p.vx[k], py0 += w.p.m[k] * w.p.vy[k], scale += w.p.m[k] * 1e-3;
  const RunResult r = run_at(w, 0.5, 5000, 500);
  double px = 0, py = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k) px += w.p.m[k] * w.p.vx[k], py += w.p.m[k] * w.p.vy[k];
  EXPECT_NEAR(px, px0, 1e-12 * scale);
  EXPECT_NEAR(py, py0, 1e-12 * scale);
  const double e0 = r.ledger.kinetic[0] + r.ledger.bond[0];
  for (std::size_t s = 0; s < r.ledger.kinetic.size(); ++s) EXPECT_LT(std::abs(r.ledger.balance_error(s)), 1e-6 * e0) << s;
}
