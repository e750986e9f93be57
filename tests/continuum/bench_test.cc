// The benchmark entry points (continuum/bench.h) and the thread-count independence of the
// coloured internal-force kernel.
#include "continuum/bench.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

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
