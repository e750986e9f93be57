// The network model (network/effective_elastic.h, docs/physics.md section 10) against the
// lattices' closed forms (calibrate/lattice.h), the bounds' order on an irregular network,
// Hill-Mandel, and the affine sum against the assembled K.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "calibrate/lattice.h"
#include "core/errors.h"
#include "dem/scene/sample.h"
#include "dem/world.h"
#include "network/effective_elastic.h"

namespace granlab::network {
namespace {

constexpr double kR = 1e-3, kGap = 1e-4, kS = 2 * kR + kGap;

dem::World lattice(const char* kind, int rows, int cols) {
  dem::World w;
  dem::build_lattice(w, {granlab::enum_of<dem::LatticeKind>(kind, dem::kLatticeKindNames), rows, cols, kGap}, kR, 2650.0);
  dem::bond_pairs_within(w, 1.5 * kGap);
  return w;
}

calibrate::SquareLattice constants(const dem::World& w) {
  return {kS, kR, w.bonds.kn[0], w.bonds.ks[0], w.bonds.kr[0]};
}

// |C - C_ref| / max |C_ref| entry by entry, C16 and C26 against 0.
double relative_error(const Eigen::Matrix3d& C, const calibrate::PlaneStiffness& ref) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  R(0, 0) = ref.C11_Pa, R(1, 1) = ref.C22_Pa, R(0, 1) = R(1, 0) = ref.C12_Pa, R(2, 2) = ref.C66_Pa;
  return (C - R).cwiseAbs().maxCoeff() / R.cwiseAbs().maxCoeff();
}

void expect_all_equal(const ElasticEstimates& e, const calibrate::PlaneStiffness& ref) {
  // Round-off of sums over a few hundred bonds: 1e-10 relative leaves a factor 1e4 of room.
  EXPECT_LT(relative_error(e.affine, ref), 1e-10);
  EXPECT_LT(relative_error(e.ritz, ref), 1e-10);
  EXPECT_LT(relative_error(e.local, ref), 1e-10);
  EXPECT_LT(relative_error(e.exact, ref), 1e-10);
}

TEST(NetworkLattice, SquareLatticeAllEstimatesEqualTheClosedForm) {
  const dem::World w = lattice("square", 14, 14);
  // Edges half-way between rows and columns: 10 x 10 cells of s^2, each with one x-bond and
  // one y-bond of segment inside, the edge-crossing bonds counted by half.
  const dem::Window win{kR + 1.5 * kS, kR + 11.5 * kS, kR + 1.5 * kS, kR + 11.5 * kS};
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, win);
  EXPECT_EQ(e.net.n_inside, 100u);
  EXPECT_NEAR(e.net.coordination, 4.0, 1e-12);
  EXPECT_GT(e.net.n_free, 0u);
  expect_all_equal(e, calibrate::square_lattice_long_wave(constants(w)));
}

TEST(NetworkLattice, HexagonalLatticeAllEstimatesEqualTheClosedForm) {
  const dem::World w = lattice("hexagonal", 16, 14);
  const double h = kS * std::sqrt(3.0) / 2.0;
  // 8 x 4 periodic cells of s x 2h (two disks each), no centre on an edge.
  const dem::Window win{kR + 1.25 * kS, kR + 9.25 * kS, kR + 1.5 * h, kR + 9.5 * h};
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, win);
  EXPECT_EQ(e.net.n_inside, 64u);
  EXPECT_NEAR(e.net.coordination, 6.0, 1e-12);
  const calibrate::PlaneStiffness ref = calibrate::hexagonal_lattice_long_wave(constants(w));
  expect_all_equal(e, ref);
  // Isotropy of the closed form, and the plane moduli from it.
  EXPECT_NEAR(ref.C66_Pa, 0.5 * (ref.C11_Pa - ref.C12_Pa), 1e-12 * ref.C11_Pa);
  const UniaxialModuli m = uniaxial_moduli(e.exact);
  const double E = (ref.C11_Pa * ref.C11_Pa - ref.C12_Pa * ref.C12_Pa) / ref.C11_Pa;
  EXPECT_NEAR(m.E_x_Pa, E, 1e-10 * E);
  EXPECT_NEAR(m.E_y_Pa, E, 1e-10 * E);
  EXPECT_NEAR(m.nu_xy, ref.C12_Pa / ref.C11_Pa, 1e-10);
}

// A square lattice with random positions and radii before bonding, one disk removed.
dem::World irregular(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dem::World w;
  const double gap = 0.3e-3, s = 2.2e-3 + gap;
  for (int r = 0; r < 14; ++r)
    for (int c = 0; c < 14; ++c) {
      if (r == 7 && c == 6) continue;  // the vacancy
      w.p.add(c * s + 0.2 * gap * u(rng), r * s + 0.2 * gap * u(rng), kR * (1.0 + 0.1 * u(rng)), 2650.0);
    }
  dem::bond_pairs_within(w, 0.8e-3);
  return w;
}

const dem::Window kIrregularWindow{2.4e-3, 30.5e-3, 2.6e-3, 30.1e-3};

double smallest_eigenvalue(const Eigen::Matrix3d& M) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (M + M.transpose())).eigenvalues().minCoeff();
}

TEST(NetworkBounds, AffineAboveRitzAboveExactOnAnIrregularNetwork) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const dem::World w = irregular(seed);
    const ElasticEstimates e = effective_elastic(w.p, w.bonds, kIrregularWindow);
    const double scale = e.affine.norm();
    EXPECT_GE(smallest_eigenvalue(e.affine - e.ritz), -1e-12 * scale) << "seed " << seed;
    EXPECT_GE(smallest_eigenvalue(e.ritz - e.exact), -1e-12 * scale) << "seed " << seed;
    EXPECT_GT(smallest_eigenvalue(e.exact), 0.0);
    // Strictly softer, by a visible margin: the irregular bonds leave out-of-balance forces.
    EXPECT_LT(e.exact.trace(), 0.98 * e.affine.trace()) << "seed " << seed;
    EXPECT_LT(e.ritz.trace(), e.affine.trace() * (1 - 1e-4)) << "seed " << seed;
    EXPECT_LT(e.exact_residual, 1e-10);
    EXPECT_EQ(e.ritz_rank, 3u);
  }
}

TEST(NetworkBounds, HillMandelLoveWeberStressOfTheSolvedFieldIsTheEnergyStiffness) {
  const dem::World w = irregular(4);
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, kIrregularWindow);
  const Eigen::Matrix3d S = love_weber_stress(w.p, w.bonds, e.net.weight, e.net.area_m2, e.exact_fields);
  EXPECT_LT((S - e.exact).cwiseAbs().maxCoeff(), 1e-9 * e.exact.cwiseAbs().maxCoeff());
  // The affine field rotates no disk and displaces every one by eps x: its virtual work is
  // also the branch sum, so it must equal C_aff. The Ritz field is not in equilibrium, and
  // its mean stress is not C_RR: the identity is the equilibrium's, not a tautology.
  const Eigen::Matrix3d Sa = love_weber_stress(w.p, w.bonds, e.net.weight, e.net.area_m2, e.affine_fields);
  EXPECT_LT((Sa - e.affine).cwiseAbs().maxCoeff(), 1e-9 * e.affine.cwiseAbs().maxCoeff());
  const Eigen::MatrixXd ritz_field = e.affine_fields + e.relaxation_fields;
  const Eigen::Matrix3d Sl = love_weber_stress(w.p, w.bonds, e.net.weight, e.net.area_m2, ritz_field);
  EXPECT_GT((Sl - e.local).cwiseAbs().maxCoeff(), 1e-6 * e.local.cwiseAbs().maxCoeff());
}

TEST(NetworkAffine, ClosedFormSumEqualsTheAssembledQuadraticForm) {
  const dem::World w = irregular(5);
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, kIrregularWindow);
  const Eigen::Matrix3d C = affine_closed_form(w.p, w.bonds, e.net.weight, e.net.area_m2);
  EXPECT_LT((C - e.affine).cwiseAbs().maxCoeff(), 1e-12 * e.affine.cwiseAbs().maxCoeff());
}

TEST(NetworkWindow, SegmentFractionClipsAtTheEdges) {
  const dem::Window w{0, 1, 0, 1};
  EXPECT_DOUBLE_EQ(segment_fraction_in_window(0.2, 0.2, 0.8, 0.8, w), 1.0);
  EXPECT_DOUBLE_EQ(segment_fraction_in_window(0.5, 0.5, 1.5, 0.5, w), 0.5);
  EXPECT_DOUBLE_EQ(segment_fraction_in_window(-1.0, 0.5, 2.0, 0.5, w), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(segment_fraction_in_window(1.2, 0.0, 1.2, 1.0, w), 0.0);
  EXPECT_NEAR(segment_fraction_in_window(-0.5, 0.25, 0.5, 1.25, w), 0.25, 1e-15);  // across a corner
  EXPECT_DOUBLE_EQ(segment_fraction_in_window(-0.5, 0.5, 0.5, 1.5, w), 0.0);       // touching it
}

TEST(NetworkWindow, AnIsolatedDiskIsFloatingAndPinned) {
  dem::World w = irregular(6);
  // Break every bond of one interior disk: it is then a loose cluster of one.
  const int lone = 100;
  for (std::size_t k = 0; k < w.bonds.size(); ++k)
    if (w.bonds.i[k] == lone || w.bonds.j[k] == lone) w.bonds.broken[k] = 1;
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, kIrregularWindow);
  EXPECT_EQ(e.net.n_floating, 1u);
  EXPECT_TRUE(e.net.floating[lone]);
  EXPECT_TRUE(e.exact.allFinite());
  EXPECT_EQ(e.exact_fields.row(3 * lone).norm(), 0.0);
  EXPECT_GE(smallest_eigenvalue(e.ritz - e.exact), -1e-12 * e.affine.norm());
}

TEST(NetworkWindow, AWindowWithoutBondsIsAnError) {
  const dem::World w = irregular(7);
  EXPECT_THROW(effective_elastic(w.p, w.bonds, {100.0, 101.0, 100.0, 101.0}), ResultError);
  EXPECT_THROW(effective_elastic(w.p, w.bonds, {1.0, 1.0, 0.0, 1.0}), ResultError);
}

}  // namespace
}  // namespace granlab::network
