// The bond schedule (dem/bond_kernel.h): one greedy colouring below kBlockFromParticles;
// above it particle blocks, each coloured among its own bonds, and the seam between them.
// Every bond is scheduled once, no colour has two bonds on one particle, and the blocked
// forces are the plain sum's to round-off (only the order of each particle's sum differs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dem/bond_kernel.h"
#include "dem/reorder.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

World turned_lattice(int rows, int cols) {
  World w = square_lattice(rows, cols);
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    w.p.x[k] += 2e-5 * std::sin(double(k));
    w.p.y[k] += 2e-5 * std::cos(1.3 * double(k));
    w.p.phi[k] = 1e-3 * std::sin(0.7 * double(k));
  }
  return w;
}

}  // namespace

TEST(BondSchedule, BlockCountIsEvenAndBlocksFitTheirBound) {
  EXPECT_EQ(bond_block_count(kBlockFromParticles - 1), 1u);
  for (std::size_t n : {kBlockFromParticles, std::size_t(10000), std::size_t(99856), std::size_t(1000000)}) {
    const std::size_t nb = bond_block_count(n);
    EXPECT_EQ(nb % 2, 0u) << n;
    EXPECT_LE((n + nb - 1) / nb, kBlockParticles) << n;
    EXPECT_GT((n + nb - 1) / nb, kBlockParticles / 2) << n;  // not more blocks than needed
  }
}

TEST(BondSchedule, SmallSampleHasTheOneGreedyColouring) {
  const World w = turned_lattice(40, 50);
  ASSERT_LT(w.p.size(), kBlockFromParticles);
  const BondSchedule a = schedule_bonds(w.bonds, w.p.size()), b = colour_bonds(w.bonds, w.p.size());
  EXPECT_EQ(a.blocks, 1u);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.colour_start, b.colour_start);
  EXPECT_EQ(a.group_start, (std::vector<std::size_t>{0, b.colours()}));
}

TEST(BondSchedule, BlocksPartitionTheBondsAndNoColourSharesAParticle) {
  World w = turned_lattice(100, 110);
  reorder_world(w, hilbert_order(w.p));
  const BondSchedule s = schedule_bonds(w.bonds, w.p.size());
  const std::size_t nb = bond_block_count(w.p.size()), size = (w.p.size() + nb - 1) / nb;
  ASSERT_EQ(s.blocks, nb);
  ASSERT_EQ(s.group_start.size(), nb + 2);
  EXPECT_TRUE(s.contiguous);  // reorder_world stores the bonds in the run's schedule
  std::vector<int> seen_bond(w.bonds.size(), 0);
  std::size_t seam = 0;
  for (std::size_t g = 0; g <= nb; ++g) {
    for (std::size_t c = s.group_start[g]; c < s.group_start[g + 1]; ++c) {
      std::set<int> ends;
      for (std::size_t q = s.colour_start[c]; q < s.colour_start[c + 1]; ++q) {
        const std::uint32_t k = s.order[q];
        ++seen_bond[k];
        const int i = w.bonds.i[k], j = w.bonds.j[k];
        ASSERT_TRUE(ends.insert(i).second) << "colour " << c;
        ASSERT_TRUE(ends.insert(j).second) << "colour " << c;
        const bool inner = std::size_t(i) / size == std::size_t(j) / size;
        if (g < nb) {
          ASSERT_TRUE(inner && std::size_t(i) / size == g) << k;
        } else {
          ASSERT_FALSE(inner) << k;
          ++seam;
        }
      }
    }
  }
  EXPECT_TRUE(std::all_of(seen_bond.begin(), seen_bond.end(), [](int n) { return n == 1; }));
  // Hilbert blocks are compact patches: their seam is a small part of the bonds.
  EXPECT_LT(double(seam), 0.1 * double(w.bonds.size()));
  std::printf("%zu blocks, %zu colours, %zu of %zu bonds on the seam\n", nb, s.colours(), seam, w.bonds.size());
}

TEST(BondSchedule, BlockedForcesAreThePlainSumToRoundOff) {
  World plain = turned_lattice(100, 110);
  reorder_world(plain, hilbert_order(plain.p));
  World blocked = plain;
  add_bond_forces(plain.p, plain.bonds);
  const BondSchedule s = schedule_bonds(blocked.bonds, blocked.p.size());
  ASSERT_GT(s.blocks, 1u);
  add_bond_forces(blocked.p, blocked.bonds, s);
  double f_max = 0, t_max = 0;
  for (std::size_t k = 0; k < plain.p.size(); ++k)
    f_max = std::max({f_max, std::abs(plain.p.fx[k]), std::abs(plain.p.fy[k])}), t_max = std::max(t_max, std::abs(plain.p.t[k]));
  ASSERT_GT(f_max, 0.0);
  // A particle's four bond forces summed in another order: a few ulps of the largest term.
  for (std::size_t k = 0; k < plain.p.size(); ++k) {
    ASSERT_NEAR(blocked.p.fx[k], plain.p.fx[k], 1e-14 * f_max) << k;
    ASSERT_NEAR(blocked.p.fy[k], plain.p.fy[k], 1e-14 * f_max) << k;
    ASSERT_NEAR(blocked.p.t[k], plain.p.t[k], 1e-14 * t_max) << k;
  }
  for (std::size_t k = 0; k < plain.bonds.size(); ++k) ASSERT_EQ(blocked.bonds.theta[k], plain.bonds.theta[k]) << k;
}

TEST(BondSchedule, KernelScratchIsTheSchedulesAndStopsGrowing) {
  // The vector kernel's buffers belong to the schedule's workspace (freed with it), reach
  // their size on the first call and stay there; a copied schedule starts without them; two
  // threads calling the kernel on one schedule at once (one of them in scratch of its own)
  // get the bits of a call alone.
  World base = turned_lattice(100, 110);
  reorder_world(base, hilbert_order(base.p));
  const BondSchedule s = schedule_bonds(base.bonds, base.p.size());
  ASSERT_GT(s.blocks, 1u);
  EXPECT_EQ(s.workspace.bytes(), 0u);
  World alone = base;
  add_bond_forces(alone.p, alone.bonds, s);
  const std::size_t bytes = s.workspace.bytes();
  EXPECT_GT(bytes, 6 * sizeof(double) * base.bonds.size() / s.blocks);
  for (int call = 0; call < 20; ++call) {
    World w = base;
    add_bond_forces(w.p, w.bonds, s);
  }
  EXPECT_EQ(s.workspace.bytes(), bytes);
  const BondSchedule copy = s;
  EXPECT_EQ(copy.workspace.bytes(), 0u);
  EXPECT_EQ(copy.order, s.order);
  World both[2] = {base, base};
#pragma omp parallel for num_threads(2)
  for (int t = 0; t < 2; ++t) add_bond_forces(both[t].p, both[t].bonds, s);
  for (const World& w : both)
    for (std::size_t k = 0; k < base.p.size(); ++k) {
      ASSERT_EQ(w.p.fx[k], alone.p.fx[k]) << k;
      ASSERT_EQ(w.p.fy[k], alone.p.fy[k]) << k;
      ASSERT_EQ(w.p.t[k], alone.p.t[k]) << k;
    }
}
