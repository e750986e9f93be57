// One-element exact results and the patch test for the CST operator.
#include "continuum/elastic_operator.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace granlab::continuum {
namespace {

Mesh unit_triangle() {
  Mesh m;
  m.x = {{0, 0}, {1, 0}, {0, 1}};
  m.tri = {{0, 1, 2}};
  return m;
}

// E = 1, nu = 0, plane stress: C = diag(1, 1, 1/2), A = 1/2, B by hand from b = (-1, 1, 0),
// c = (-1, 0, 1). K = A B^T C B, worked out on paper (dofs u1 v1 u2 v2 u3 v3).
TEST(ElasticOperator, SingleCstStiffnessMatchesHandValues) {
  const Mesh m = unit_triangle();
  const ElasticOperator op(m, isotropic(1.0, 0.0, 1.0, Plane::kStress));
  Eigen::Matrix<double, 6, 6> hand;
  hand << 0.75, 0.25, -0.5, -0.25, -0.25, 0,
          0.25, 0.75, 0, -0.25, -0.25, -0.5,
          -0.5, 0, 0.5, 0, 0, 0,
          -0.25, -0.25, 0, 0.25, 0.25, 0,
          -0.25, -0.25, 0, 0.25, 0.25, 0,
          0, -0.5, 0, 0, 0, 0.5;
  EXPECT_LT((op.element_stiffness(0) - hand).cwiseAbs().maxCoeff(), 1e-15);
  // The element-by-element force is the same operator: f = -K u for unit vectors.
  for (int d = 0; d < 6; ++d) {
    Vec u = Vec::Zero(6), f;
    u[d] = 1.0;
    op.internal_force(u, f);
    EXPECT_LT((f + hand.col(d)).cwiseAbs().maxCoeff(), 1e-15) << "dof " << d;
  }
  // Lumped mass rho A / 3 on every dof.
  EXPECT_NEAR(op.lumped_mass()[3], 1.0 / 6.0, 1e-15);
}

// Plane strain with nu = 0.25: three rigid modes give zero force, and a uniaxial strain e_xx
// gives s_xx = E(1-nu)/((1+nu)(1-2nu)), s_yy = E nu/((1+nu)(1-2nu)).
TEST(ElasticOperator, RigidModesAndPlaneStrainStress) {
  Mesh m;
  m.x = {{0.1, 0.2}, {1.3, 0.1}, {0.4, 0.9}};
  m.tri = {{0, 1, 2}};
  const double E = 7e9, nu = 0.25;
  const ElasticOperator op(m, isotropic(E, nu, 2000, Plane::kStrain));
  Vec f;
  for (int mode = 0; mode < 3; ++mode) {
    Vec u(6);
    for (int n = 0; n < 3; ++n) {
      const auto& p = m.x[n];
      u[2 * n] = mode == 0 ? 1.0 : mode == 1 ? 0.0 : -p.y();
      u[2 * n + 1] = mode == 0 ? 0.0 : mode == 1 ? 1.0 : p.x();
    }
    op.internal_force(u, f);
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-15 * E) << "rigid mode " << mode;
  }
  Vec u(6);
  for (int n = 0; n < 3; ++n) u.segment<2>(2 * n) << 1e-3 * m.x[n].x(), 0.0;
  const Eigen::Vector3d s = op.stress(0, u);
  const double f0 = E / ((1 + nu) * (1 - 2 * nu));
  EXPECT_NEAR(s[0], 1e-3 * f0 * (1 - nu), 1e-9 * E);
  EXPECT_NEAR(s[1], 1e-3 * f0 * nu, 1e-9 * E);
  EXPECT_NEAR(s[2], 0.0, 1e-9 * E);
  EXPECT_NEAR(op.strain_energy(u), 0.5 * triangle_area(m, 0) * 1e-3 * s[0], 1e-12 * E);
}

// Patch test: on a distorted mesh a linear displacement field u = a + G x gives the constant
// strain sym(G) in every element and zero residual force at every interior node.
TEST(ElasticOperator, PatchTestOnDistortedMesh) {
  for (Pattern pattern : {Pattern::kUnionJack, Pattern::kCrossed}) {
    Mesh m = rectangle(2.0, 1.0, 6, 4, pattern);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jiggle(-0.06, 0.06);
    for (auto& p : m.x)
      if (p.x() > 1e-9 && p.x() < 2 - 1e-9 && p.y() > 1e-9 && p.y() < 1 - 1e-9) p += Eigen::Vector2d(jiggle(rng), jiggle(rng));
    const ElasticOperator op(m, orthotropic(3.0, 2.0, 0.4, 0.7, 1.0));
    Eigen::Matrix2d G;
    G << 0.3, -0.2, 0.5, 0.1;
    Vec u(m.num_dofs()), f;
    for (int n = 0; n < m.num_nodes(); ++n) u.segment<2>(2 * n) = Eigen::Vector2d(0.01, -0.02) + G * m.x[n];
    const Eigen::Vector3d eps(G(0, 0), G(1, 1), G(0, 1) + G(1, 0));
    for (int e = 0; e < static_cast<int>(m.tri.size()); ++e) EXPECT_LT((op.strain(e, u) - eps).norm(), 1e-12);
    op.internal_force(u, f);
    double interior = 0.0, boundary = 0.0;
    for (int n = 0; n < m.num_nodes(); ++n) {
      const auto& p = m.x[n];
      const bool on_edge = p.x() < 1e-9 || p.x() > 2 - 1e-9 || p.y() < 1e-9 || p.y() > 1 - 1e-9;
      (on_edge ? boundary : interior) = std::max(on_edge ? boundary : interior, f.segment<2>(2 * n).norm());
    }
    EXPECT_GT(boundary, 0.1);  // the boundary carries the tractions sigma . n
    EXPECT_LT(interior, 1e-12);
  }
}

// The element bound is an upper bound on omega_max; power iteration approaches it from below.
// The assembled K is that of the element triplets summed by setFromTriplets, pattern and
// values to the last bit, on a distorted crossed mesh with a crack seam (duplicated nodes)
// and an orthotropic law with exact zeros in C (C12 = 0).
TEST(ElasticOperator, StiffnessIsTheTripletSumBitForBit) {
  for (Pattern pattern : {Pattern::kUnionJack, Pattern::kCrossed}) {
    Mesh mesh = block_under_outline(1.0, {{0.0, 0.7}, {0.4, 0.9}, {1.0, 0.8}}, 16, 10, pattern);
    if (pattern == Pattern::kUnionJack) mesh = rectangle(1.0, 0.5, 16, 10, pattern);
    if (pattern == Pattern::kUnionJack) add_crack_seam(mesh, 0.25, 0.25, 0.75, 1e-9);
    const ElasticOperator op(mesh, orthotropic(4e9, 1.5e9, 0.0, 0.8e9, 1670));
    std::vector<Eigen::Triplet<double>> trip;
    for (int e = 0; e < static_cast<int>(op.elements().size()); ++e) {
      const auto Ke = op.element_stiffness(e);
      const auto& n = op.elements()[e].node;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) trip.emplace_back(2 * n[a / 2] + a % 2, 2 * n[b / 2] + b % 2, Ke(a, b));
    }
    Eigen::SparseMatrix<double> ref(op.num_dofs(), op.num_dofs());
    ref.setFromTriplets(trip.begin(), trip.end());
    const Eigen::SparseMatrix<double> K = op.stiffness();
    ASSERT_TRUE(K.isCompressed());
    ASSERT_EQ(K.nonZeros(), ref.nonZeros());
    EXPECT_EQ(std::memcmp(K.outerIndexPtr(), ref.outerIndexPtr(), sizeof(int) * (K.outerSize() + 1)), 0);
    EXPECT_EQ(std::memcmp(K.innerIndexPtr(), ref.innerIndexPtr(), sizeof(int) * K.nonZeros()), 0);
    EXPECT_EQ(std::memcmp(K.valuePtr(), ref.valuePtr(), sizeof(double) * K.nonZeros()), 0);
  }
}

TEST(ElasticOperator, ElementBoundIsAboveAssembledOmegaMax) {
  const Mesh m = rectangle(1.0, 0.5, 20, 10, Pattern::kUnionJack);
  const ElasticOperator op(m, isotropic(1e9, 0.3, 1000, Plane::kStrain));
  const double bound = op.omega_max_element_bound(), power = op.omega_max_power(400);
  EXPECT_GE(bound, power);
  EXPECT_LT(bound, 2.0 * power);  // and not uselessly loose
}

}  // namespace
}  // namespace granlab::continuum
