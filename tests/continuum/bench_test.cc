// The benchmark entry points (continuum/bench.h) and the thread-count independence of the
// coloured internal-force kernel.
#include "continuum/bench.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "continuum/elastic_operator.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace granlab::continuum {
namespace {

// No two elements of a colour share a node (the condition for a race-free scatter).
TEST(ForceKernel, ColoursShareNoNode) {
  for (Pattern pattern : {Pattern::kUnionJack, Pattern::kCrossed}) {
    const Mesh mesh = rectangle(1.0, 1.0, 30, 20, pattern);
    const ElasticOperator elastic(mesh, isotropic(1e9, 0.3, 1000, Plane::kStrain));
    EXPECT_LE(elastic.num_colours(), 16);
    // No node is touched twice within a colour, and every element is in exactly one colour.
    const ElementArrays& e = elastic.coloured_elements();
    ASSERT_EQ(e.size(), int(mesh.tri.size()));
    ASSERT_EQ(e.colour_begin.front(), 0);
    ASSERT_EQ(e.colour_begin.back(), e.size());
    for (int c = 0; c < e.num_colours(); ++c) {
      std::vector<int> seen(mesh.num_nodes(), 0);
      for (int k = e.colour_begin[c]; k < e.colour_begin[c + 1]; ++k)
        for (int dof : {e.dof0[k], e.dof1[k], e.dof2[k]}) EXPECT_EQ(seen[dof / 2]++, 0) << "colour " << c;
    }
    // f = -K u for a random u is the same operator whatever the visiting order (1e-12 of |f|).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Vec u(mesh.num_dofs()), f;
    for (int d = 0; d < u.size(); ++d) u[d] = uni(rng);
    elastic.internal_force(u, f);
    const Vec Ku = elastic.stiffness() * u;
    EXPECT_LT((f + Ku).cwiseAbs().maxCoeff(), 1e-12 * Ku.cwiseAbs().maxCoeff());
  }
}

// 1 and 2 threads give bit-identical forces on a mesh large enough to run in parallel.
TEST(ForceKernel, BitIdenticalAcrossThreadCounts) {
#ifdef _OPENMP
  const Mesh mesh = rectangle(1.0, 1.0, 160, 120, Pattern::kUnionJack);  // 38400 elements: the parallel path
  const ElasticOperator elastic(mesh, orthotropic(4e9, 1.5e9, 0.3e9, 0.8e9, 1670));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uni(-1e-6, 1e-6);
  Vec u(mesh.num_dofs()), f1, f2, f3;
  for (int d = 0; d < u.size(); ++d) u[d] = uni(rng);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  elastic.internal_force(u, f1);
  omp_set_num_threads(2);
  elastic.internal_force(u, f2);
  omp_set_num_threads(3);
  elastic.internal_force(u, f3);
  omp_set_num_threads(saved);
  EXPECT_TRUE(f1 == f2);
  EXPECT_TRUE(f1 == f3);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

// The vector kernel (Highway, the processor's widest target) gives the scalar kernel's bits,
// colour by colour, on a distorted mesh of both patterns with an orthotropic law and a
// displacement that has exact and signed zeros among random values.
TEST(ForceKernel, VectorMatchesScalarBitForBit) {
  std::printf("element kernel target: %s\n", element_kernel_target());
  const std::vector<Eigen::Vector2d> top = {{0.0, 0.8}, {0.3, 1.1}, {0.7, 0.9}, {1.0, 1.2}};
  for (Pattern pattern : {Pattern::kUnionJack, Pattern::kCrossed}) {
    const Mesh mesh = block_under_outline(1.0, top, 37, 23, pattern);
    const ElasticOperator elastic(mesh, orthotropic(4e9, 1.5e9, 0.3e9, 0.8e9, 1670));
    const ElementArrays& els = elastic.coloured_elements();
    const Eigen::Matrix3d& M = elastic.material().C;
    const PlaneC C{M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2), M(2, 0), M(2, 1), M(2, 2)};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1e-6, 1e-6);
    Vec u(mesh.num_dofs());
    for (int d = 0; d < u.size(); ++d) u[d] = d % 7 == 0 ? 0.0 : d % 11 == 0 ? -0.0 : uni(rng);
    Vec fs = Vec::Zero(u.size()), fv = Vec::Zero(u.size());
    for (int c = 0; c < els.num_colours(); ++c) {
      element_forces_scalar(els, els.colour_begin[c], els.colour_begin[c + 1], C, u.data(), fs.data());
      element_forces(els, els.colour_begin[c], els.colour_begin[c + 1], C, u.data(), fv.data());
    }
    EXPECT_EQ(std::memcmp(fs.data(), fv.data(), sizeof(double) * fs.size()), 0);
    Vec f;
    elastic.internal_force(u, f);
    EXPECT_EQ(std::memcmp(fs.data(), f.data(), sizeof(double) * fs.size()), 0);
  }
}

// The bench entry points return finite positive numbers (no wall-time assertion: the values
// are printed for the record), and the trade-off's error falls with resolution.
TEST(Bench, EntryPointsReturnFiniteNumbers) {
  for (int n : {16, 64, 256}) {  // 512, 8192, 131072 elements
    const double one = ns_per_element_update(n, n, 2000000 / (2 * n * n) + 1, 1);
    const double two = ns_per_element_update(n, n, 2000000 / (2 * n * n) + 1, 2);
    std::printf("internal force, %d elements: %.2f ns per element update (1 thread), %.2f (2 threads)\n", 2 * n * n, one, two);
    EXPECT_GT(one, 0.0);
    EXPECT_TRUE(std::isfinite(two));
  }
  const auto curve = mesh_tradeoff(isotropic(2.92e9, 0.27, 1670.0, Plane::kStrain), {10, 20, 40});
  ASSERT_EQ(curve.size(), 3u);
  for (const auto& p : curve) std::printf("mesh trade-off: %d el/wavelength, error %.4f%%, %.4f s\n", p.elements_per_wavelength, 100 * p.error, p.seconds);
  EXPECT_GT(curve[0].error, curve[1].error);
  EXPECT_GT(curve[1].error, curve[2].error);
}

}  // namespace
}  // namespace granlab::continuum
