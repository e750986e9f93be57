// The step loop's fused path (one pass for the first half step, quiet steps' last kicks
// deferred into the next pass, blocks advanced inside the bond stage) against the reference
// path (plain kick, drift, forces, kick every step): the same bits, positions, velocities,
// samples and energy ledger, with and without crack growth, on one block and on several.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dem/crack_growth.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

struct Outcome {
  World w;
  RunResult r;
};

Outcome run_path(World w, bool reference, std::size_t steps, bool crack_growth, CrackLog* log) {
  const StableStep st = stable_step(w.p, w.bonds);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = steps;
  o.sample_every = 7;  // quiet steps between the samples and the energy checks
  o.reference_loop = reference;
  if (crack_growth) o.evolution = make_crack_growth(CrackLaw{}, log, false);
  RunResult r = run(w, o, st);
  return {std::move(w), std::move(r)};
}

void expect_same(const Outcome& a, const Outcome& b) {
  for (auto f : {&Particles::x, &Particles::y, &Particles::phi, &Particles::vx, &Particles::vy, &Particles::w})
    EXPECT_TRUE(same_bits(a.w.p.*f, b.w.p.*f));
  EXPECT_TRUE(same_bits(a.w.bonds.c, b.w.bonds.c));
  EXPECT_EQ(a.w.bonds.broken, b.w.bonds.broken);
  EXPECT_TRUE(same_bits(a.r.time_s, b.r.time_s));
  for (const LedgerField& field : kLedgerFields)
    EXPECT_TRUE(same_bits(a.r.ledger.*field.series, b.r.ledger.*field.series)) << field.name;
  EXPECT_EQ(a.r.steps_done, b.r.steps_done);
  EXPECT_EQ(a.r.bonds_broken, b.r.bonds_broken);
}

}  // namespace

TEST(StepLoop, FusedPathIsTheReferencePathBitForBit) {
  const World w = random_lattice(21, 12, 14);
  const Outcome fused = run_path(w, false, 1000, false, nullptr);
  const Outcome reference = run_path(w, true, 1000, false, nullptr);
  EXPECT_TRUE(fused.r.plan.bonds_only);
  expect_same(fused, reference);
}

// More than kBlockFromParticles particles: the bond schedule has several blocks, and a quiet
// step's pass runs block by block inside the bond stage.
TEST(StepLoop, BlocksAdvancedInsideTheBondStageAreTheReferencePathBitForBit) {
  World w = square_lattice(92, 92);
  randomise_velocities(w, 1e-3, 1.0, 5);
  ASSERT_GT(bond_block_count(w.p.size()), 1u);
  const Outcome fused = run_path(w, false, 60, false, nullptr);
  const Outcome reference = run_path(w, true, 60, false, nullptr);
  expect_same(fused, reference);
}

// Crack growth needs every step: nothing is deferred, and breaks change the forces.
TEST(StepLoop, WithCrackGrowthTheFusedPathIsTheReferencePathBitForBit) {
  World w = random_lattice(23, 10, 12);
  randomise_velocities(w, 4.0, 2000.0, 9);  // fast enough to break bonds
  CrackLog a, b;
  const Outcome fused = run_path(w, false, 2000, true, &a);
  const Outcome reference = run_path(w, true, 2000, true, &b);
  ASSERT_GT(fused.r.bonds_broken, 0u);
  expect_same(fused, reference);
}
