// Memory order (dem/reorder.h): the Hilbert curve visits every cell once, stepping to a
// neighbour each time; reordering a sample changes no physics, only the order of sums.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "dem/bond_kernel.h"
#include "core/errors.h"
#include "dem/reorder.h"
#include "dem/scene/build_world.h"
#include "dem/scene/scene_file.h"
#include "test_util.h"

namespace granlab::dem {
namespace {

using testing::randomise_velocities;
using testing::square_lattice;

TEST(Reorder, HilbertCurveIsAWalkThroughEveryCellByUnitSteps) {
  // On a 2^order grid the index is a bijection onto 0 .. 4^order - 1, and consecutive
  // indices are edge neighbours (the property that makes it a good memory order).
  for (int order : {1, 2, 3, 5}) {
    const std::uint32_t n = 1u << order;
    std::vector<std::array<int, 2>> cell(std::size_t(n) * n, {-1, -1});
    for (std::uint32_t x = 0; x < n; ++x)
      for (std::uint32_t y = 0; y < n; ++y) {
        const std::uint64_t d = hilbert_index(x, y, order);
        ASSERT_LT(d, std::uint64_t(n) * n);
        ASSERT_EQ(cell[d][0], -1) << "index " << d << " visited twice";
        cell[d] = {int(x), int(y)};
      }
    for (std::size_t d = 1; d < cell.size(); ++d)
      ASSERT_EQ(std::abs(cell[d][0] - cell[d - 1][0]) + std::abs(cell[d][1] - cell[d - 1][1]), 1) << order << " " << d;
  }
}

// A lattice whose particles are shuffled, as a deposit leaves them.
World shuffled_lattice(int rows, int cols, unsigned seed) {
  World w = square_lattice(rows, cols);
  std::vector<std::int32_t> perm(w.p.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = std::int32_t(k);
  std::mt19937_64 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  reorder_world(w, perm);
  return w;
}

TEST(Reorder, HilbertOrderShortensTheBondsInMemory) {
  // The mean index distance |i - j| of a bond: about n/3 when shuffled; of the order of the
  // side length along the curve.
  World w = shuffled_lattice(60, 60, 3);
  auto mean_span = [](const Bonds& b) {
    double s = 0;
    for (std::size_t k = 0; k < b.size(); ++k) s += std::abs(b.i[k] - b.j[k]);
    return s / double(b.size());
  };
  const double before = mean_span(w.bonds);
  reorder_world(w, hilbert_order(w.p));
  const double after = mean_span(w.bonds);
  EXPECT_GT(before, 3600.0 / 4);
  EXPECT_LT(after, 60.0);
}

TEST(Reorder, BondsAreStoredColourByColourSoTheScheduleIsTheIdentity) {
  // Greedy colouring of a colour-sorted list reproduces the colouring (each bond of colour
  // c still finds colours 0..c-1 taken at its ends, and c free), so the schedule is the
  // identity; the colours stay within greedy's bound of 2 (degree - 1) + 1 = 7.
  World w = shuffled_lattice(30, 40, 5);
  reorder_world(w, hilbert_order(w.p));
  const BondSchedule s = colour_bonds(w.bonds, w.p.size());
  EXPECT_TRUE(s.contiguous);
  EXPECT_LE(s.colours(), 7u);
  for (std::size_t c = 0; c < s.colours(); ++c) {
    std::set<int> seen;
    for (std::size_t q = s.colour_start[c]; q < s.colour_start[c + 1]; ++q) {
      EXPECT_TRUE(seen.insert(w.bonds.i[s.order[q]]).second);
      EXPECT_TRUE(seen.insert(w.bonds.j[s.order[q]]).second);
    }
  }
}

TEST(Reorder, ReorderedRunFollowsTheSameTrajectory) {
  // The same undamped ringing in both orders: only the order of the force sums differs,
  // so positions agree to round-off (1e-12 of the spacing after 2000 steps) and so does the
  // energy, whose bond part is set by stretches of about 5e-10 m: position differences of
  // about 1e-17 m (printed) move it by a few 1e-8 relative at most.
  World a = square_lattice(24, 30);
  randomise_velocities(a, 1e-3, 1.0, 7);
  World b = a;
  const std::vector<std::int32_t> perm = hilbert_order(b.p);
  reorder_world(b, perm);
  ASSERT_NE(perm, [&] {
    std::vector<std::int32_t> id(perm.size());
    for (std::size_t k = 0; k < id.size(); ++k) id[k] = std::int32_t(k);
    return id;
  }());
  const StableStep st = stable_step(a.p, a.bonds);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = 2000;
  o.sample_every = 500;
  const RunResult ra = run(a, o, st), rb = run(b, o, st);
  double dx_max = 0, un_max = 0;
  for (std::size_t k = 0; k < perm.size(); ++k) dx_max = std::max(dx_max, std::abs(b.p.x[k] - a.p.x[perm[k]]));
  for (std::size_t k = 0; k < a.bonds.size(); ++k) un_max = std::max(un_max, std::abs(bond_strain(a.p, a.bonds, k).u_n));
  std::printf("max position difference %.3g m, max bond stretch %.3g m\n", dx_max, un_max);
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const std::size_t old = std::size_t(perm[k]);
    ASSERT_NEAR(b.p.x[k], a.p.x[old], 1e-12 * 2.1e-3) << k;
    ASSERT_NEAR(b.p.y[k], a.p.y[old], 1e-12 * 2.1e-3) << k;
    ASSERT_NEAR(b.p.phi[k], a.p.phi[old], 1e-9) << k;
  }
  const double ea = ra.ledger.kinetic.back() + ra.ledger.bond.back();
  const double eb = rb.ledger.kinetic.back() + rb.ledger.bond.back();
  EXPECT_NEAR(eb, ea, 1e-8 * ea);
}

TEST(Reorder, SceneDecidesOnceAndThePlanSaysSo) {
  const std::string path = ::testing::TempDir() + "/reorder_scene.toml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs("[sample]\nsource = \"lattice\"\nreorder = \"hilbert\"\n[sample.lattice]\nkind = \"square\"\n"
               "rows = 10\ncolumns = 12\ngap_m = 1e-4\n[bond]\nE_Pa = 2e10\n[time]\nsteps = 10\n",
               f);
    std::fclose(f);
  }
  const World h = build_world(load_scene(path));
  EXPECT_NE(h.memory_order.find("hilbert"), std::string::npos);
  EXPECT_TRUE(colour_bonds(h.bonds, h.p.size()).contiguous);
  const World n = build_world(load_scene(path, {"sample.reorder=none"}));
  EXPECT_EQ(n.memory_order, "as generated");
  RunOptions o;
  EXPECT_NE(plan_run(h, o).describe().find("memory order: hilbert"), std::string::npos);
  EXPECT_THROW(load_scene(path, {"sample.reorder=morton"}), InputError);
}

}  // namespace
}  // namespace granlab::dem
