// The particles' power cells (network/power_cells.h): against their definition on random
// points, tiling the box, the lattices' unit cells, the segment clipping, the bonds' shares
// of a cell's edge; and the bounds' order in a window that reaches the sample's surface.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

#include "dem/scene/sample.h"
#include "dem/world.h"
#include "network/effective_elastic.h"
#include "network/power_cells.h"

namespace granlab::network {
namespace {

// A jittered square lattice of polydisperse disks (radii +-14 %, positions +-0.1 mm: no two
// overlap), bonded where they nearly touch.
dem::World polydisperse(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dem::World w;
  const double s = 2.6e-3;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) w.p.add(c * s + 0.1e-3 * u(rng), r * s + 0.1e-3 * u(rng), 1e-3 * (1 + 0.14 * u(rng)), 2650.0);
  dem::bond_pairs_within(w, 0.9e-3);
  return w;
}

bool inside_polygon(const Polygon& poly, double x, double y, double tol) {
  const std::size_t n = poly.x.size();
  if (n < 3) return false;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double ex = poly.x[l] - poly.x[k], ey = poly.y[l] - poly.y[k];
    if (ex * (y - poly.y[k]) - ey * (x - poly.x[k]) < -tol * std::hypot(ex, ey)) return false;
  }
  return true;
}

TEST(NetworkCells, EveryPointIsInTheCellOfItsLeastPower) {
  const dem::World w = polydisperse(1);
  const dem::Window box = disks_extent(w.p);
  const PowerCells cells = power_cells(w.p, std::vector<std::uint8_t>(w.p.size(), 1), box);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
  for (int t = 0; t < 4000; ++t) {
    const double x = ux(rng), y = uy(rng);
    std::size_t best = 0;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < w.p.size(); ++q) {
      const double pw = std::pow(x - w.p.x[q], 2) + std::pow(y - w.p.y[q], 2) - w.p.r[q] * w.p.r[q];
      if (pw < least) least = pw, best = q;
    }
    ASSERT_TRUE(inside_polygon(cells.cell[best], x, y, 1e-12)) << "point " << t << " particle " << best;
  }
}

TEST(NetworkCells, CellsTileTheBoxAndHoldTheirDisks) {
  const dem::World w = polydisperse(2);
  const dem::Window box = disks_extent(w.p);
  const PowerCells cells = power_cells(w.p, std::vector<std::uint8_t>(w.p.size(), 1), box);
  double total = 0;
  std::size_t on_box = 0;
  for (std::size_t q = 0; q < w.p.size(); ++q) {
    total += cells.area_m2[q];
    on_box += cells.on_box[q];
    // A disk that overlaps none lies in its own power cell.
    EXPECT_GE(cells.area_m2[q], (1 - 1e-12) * M_PI * w.p.r[q] * w.p.r[q]);
    EXPECT_TRUE(inside_polygon(cells.cell[q], w.p.x[q], w.p.y[q], 0.0));
  }
  const double A = (box.x1 - box.x0) * (box.y1 - box.y0);
  EXPECT_NEAR(total, A, 1e-12 * A);
  EXPECT_EQ(on_box, 44u);  // the 12 x 12 sample's perimeter
}

TEST(NetworkCells, LatticeCellsAreTheUnitCells) {
  const double R = 1e-3, gap = 0.1e-3, s = 2 * R + gap, h = s * std::sqrt(3.0) / 2.0;
  for (const char* kind : {"square", "hexagonal"}) {
    dem::World w;
    dem::build_lattice(w, {granlab::enum_of<dem::LatticeKind>(kind, dem::kLatticeKindNames), 9, 9, gap}, R, 2650.0);
    const PowerCells cells = power_cells(w.p, std::vector<std::uint8_t>(w.p.size(), 1), disks_extent(w.p));
    const double unit = std::string(kind) == "square" ? s * s : s * h;
    for (int r = 1; r < 8; ++r)
      for (int c = 1; c < 8; ++c) {
        const std::size_t q = std::size_t(r * 9 + c);
        EXPECT_NEAR(cells.area_m2[q], unit, 1e-12 * unit) << kind << " " << r << " " << c;
        EXPECT_FALSE(cells.on_box[q]);
      }
    EXPECT_TRUE(cells.on_box[0]);
  }
}

TEST(NetworkCells, SegmentFractionInAPolygon) {
  const Polygon sq{{0, 1, 1, 0}, {0, 0, 1, 1}};
  EXPECT_DOUBLE_EQ(polygon_area(sq), 1.0);
  EXPECT_DOUBLE_EQ(segment_fraction_in_polygon(0.2, 0.2, 0.8, 0.8, sq), 1.0);
  EXPECT_DOUBLE_EQ(segment_fraction_in_polygon(0.5, 0.5, 1.5, 0.5, sq), 0.5);
  EXPECT_DOUBLE_EQ(segment_fraction_in_polygon(-1.0, 0.5, 2.0, 0.5, sq), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(segment_fraction_in_polygon(1.2, 0.0, 1.2, 1.0, sq), 0.0);
  const Polygon tri{{0, 2, 0}, {0, 0, 2}};  // the diagonal edge x + y = 2
  EXPECT_NEAR(segment_fraction_in_polygon(0.5, 0.5, 2.5, 0.5, tri), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(segment_fraction_in_polygon(0.5, 0.5, 0.5, 0.5, Polygon{}), 0.0);
}

TEST(NetworkCells, APolydispersePairSplitsAtTheContact) {
  // Touching disks of radii 1 and 2 mm: the power plane is the common tangent, so the small
  // disk's cell holds r1 / (r1 + r2) of the branch, its own radius; a Voronoi bisector would
  // give it half.
  dem::World w;
  w.p.add(0.0, 0.0, 1e-3, 2650.0);
  w.p.add(3e-3, 0.0, 2e-3, 2650.0);
  dem::add_bond(w, 0, 1);
  const PowerCells cells = power_cells(w.p, {1, 0}, {-1e-2, 1e-2, -1e-2, 1e-2});
  EXPECT_NEAR(bond_fractions_in_cells(w.p, w.bonds, cells)[0], 1.0 / 3.0, 1e-14);
}

TEST(NetworkCells, BondsAcrossTheOwnedCellsCountByHalf) {
  dem::World w;
  dem::build_lattice(w, {granlab::dem::LatticeKind::kSquare, 8, 8, 0.1e-3}, 1e-3, 2650.0);
  dem::bond_pairs_within(w, 0.15e-3);
  std::vector<std::uint8_t> owned(w.p.size(), 0);
  for (int r = 2; r < 5; ++r)
    for (int c = 1; c < 6; ++c) owned[std::size_t(r * 8 + c)] = 1;
  const std::vector<double> f = bond_fractions_in_cells(w.p, w.bonds, power_cells(w.p, owned, disks_extent(w.p)));
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    const int ends = owned[std::size_t(w.bonds.i[k])] + owned[std::size_t(w.bonds.j[k])];
    if (ends == 1) EXPECT_NEAR(f[k], 0.5, 1e-15) << "bond " << k;
    else EXPECT_EQ(f[k], 0.5 * ends) << "bond " << k;  // snapped: exactly 0 or 1
  }
}

double smallest_eigenvalue(const Eigen::Matrix3d& M) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (M + M.transpose())).eigenvalues().minCoeff();
}

TEST(NetworkBounds, OrderHoldsInAWindowThatReachesTheSurface) {
  // The rectangle overhangs the sample on two sides: the surface disks in it are left out
  // (their cells are the box's), and the bonds to them count by their share in the cells.
  for (unsigned seed : {3u, 4u}) {
    const dem::World w = polydisperse(seed);
    const ElasticEstimates e = effective_elastic(w.p, w.bonds, {-1e-3, 20e-3, 4e-3, 40e-3});
    EXPECT_GT(e.net.n_on_box, 0u);
    const double scale = e.affine.norm();
    EXPECT_GE(smallest_eigenvalue(e.affine - e.ritz), -1e-12 * scale) << "seed " << seed;
    EXPECT_GE(smallest_eigenvalue(e.ritz - e.exact), -1e-12 * scale) << "seed " << seed;
    EXPECT_GT(smallest_eigenvalue(e.exact), 0.0);
    EXPECT_LT(e.exact_residual, 1e-10);
    double owned = 0;
    for (std::size_t q = 0; q < w.p.size(); ++q) owned += e.net.inside[q] ? e.net.cell_area_m2[q] : 0.0;
    EXPECT_NEAR(owned, e.net.area_m2, 1e-15);
  }
}

}  // namespace
}  // namespace granlab::network
