// The bond search against the plain sweep it replaces: the same bonds in the same order,
// on lattices (ties in x everywhere) and on scattered disks of mixed radii.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

// The sweep along x, pair by pair, as the bond list was made before the cell grid.
std::vector<std::pair<int, int>> sweep_pairs(const Particles& p, double gap_m) {
  const std::size_t n = p.size();
  std::vector<std::int32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = std::int32_t(k);
  std::sort(order.begin(), order.end(), [&](int a, int c) { return p.x[a] < p.x[c]; });
  const double rmax = *std::max_element(p.r.begin(), p.r.end());
  std::vector<std::pair<int, int>> out;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t c = a + 1; c < n; ++c) {
      const int i = order[a], j = order[c];
      if (p.x[j] - p.x[i] > 2 * rmax + gap_m) break;
      if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) - p.r[i] - p.r[j] < gap_m) out.push_back({std::min(i, j), std::max(i, j)});
    }
  return out;
}

void expect_same_bonds(World w, double gap_m) {
  const auto expected = sweep_pairs(w.p, gap_m);
  w.bonds = Bonds{};
  bond_pairs_within(w, gap_m);
  ASSERT_EQ(w.bonds.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(w.bonds.i[k], expected[k].first) << k;
    EXPECT_EQ(w.bonds.j[k], expected[k].second) << k;
  }
}

}  // namespace

TEST(BondPairs, GridSearchGivesTheSweepsBondList) {
  expect_same_bonds(square_lattice(12, 17), 1.5e-4);
  expect_same_bonds(hex_lattice(11, 9), 1.5e-4);
  // Scattered disks, radii 0.5 to 2 mm, in a box four times wider than tall.
  World w;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (w.p.size() < 600) {
    const double x = 0.2 * u(rng), y = 0.05 * u(rng), r = 0.5e-3 + 1.5e-3 * u(rng);
    bool clear = true;  // no overlaps: the strip model needs a gap
    for (std::size_t k = 0; k < w.p.size() && clear; ++k) clear = std::hypot(w.p.x[k] - x, w.p.y[k] - y) > w.p.r[k] + r + 1e-5;
    if (clear) w.p.add(x, y, r, 2650.0);
  }
  expect_same_bonds(w, 2e-3);
  expect_same_bonds(w, 1e-4);
  // One far-away disk: the grid must stay small (its side grows) and still find every pair.
  w.p.add(1e3, 1e3, 1e-3, 2650.0);
  expect_same_bonds(w, 2e-3);
}
