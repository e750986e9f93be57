// Stress intensity of a centre crack under remote tension: the J-integral and displacement
// correlation against K_I = sigma sqrt(pi a) sqrt(sec(pi a / W)) (Feddersen).
#include "continuum/fracture.h"

#include <gtest/gtest.h>

#include "core/errors.h"

#include <cmath>
#include <random>

namespace granlab::continuum {
namespace {

struct CentreCrackPlate {
  double W = 1.0, H = 1.5, a = 0.1, sigma = 1e6;
  // Graded grid: h_tip = a/40 within `margin` of the crack, growing by 1.15 per cell to h_far.
  double h_tip = 0.0025, h_far = 0.05, margin = 0.1;
  PlaneElasticity material = isotropic(2.92e9, 0.27, 1670, Plane::kStrain);
  Mesh mesh;
  CrackSeam seam;
  Vec u;

  // Remote tension sigma on the top and bottom edges as consistent nodal forces (sigma l / 2 per
  // edge node); rigid motion held at the centre of the bottom (u_x, u_y) and top (u_x) edges,
  // which is exact because the problem is symmetric about x = W/2.
  void solve() {
    mesh = grid(graded_axis(W, W / 2 - a - margin, W / 2 + a + margin, h_tip, h_far),
                graded_axis(H, H / 2 - margin, H / 2 + margin, h_tip, h_far), Pattern::kUnionJack);
    const double h = h_tip;
    seam = add_crack_seam(mesh, H / 2, W / 2 - a, W / 2 + a, 1e-3 * h);
    const ElasticOperator elastic(mesh, material);
    Vec f = Vec::Zero(mesh.num_dofs());
    std::vector<std::pair<int, double>> fixed;
    std::vector<int> top, bottom;  // in x order: nodes are numbered row by row
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      const auto& p = mesh.x[n];
      if (p.y() > H - 1e-9) top.push_back(n);
      if (p.y() < 1e-9) bottom.push_back(n);
      if ((p.y() > H - 1e-9 || p.y() < 1e-9) && std::abs(p.x() - W / 2) < 1e-9) {
        fixed.emplace_back(2 * n, 0.0);
        if (p.y() < 1e-9) fixed.emplace_back(2 * n + 1, 0.0);
      }
    }
    add_edge_traction(mesh, top, {0.0, sigma}, f);
    add_edge_traction(mesh, bottom, {0.0, -sigma}, f);
    u = solve_static(elastic, fixed, f);
    E_prime = crack_modulus_x(material);
    J_small = j_integral(mesh, elastic, u, {mesh.x[seam.tip_right], {1, 0}}, 0.01, 0.03);
    J_large = j_integral(mesh, elastic, u, {mesh.x[seam.tip_right], {1, 0}}, 0.03, 0.06);
    J_left = j_integral(mesh, elastic, u, {mesh.x[seam.tip_left], {-1, 0}}, 0.03, 0.06);
    dc = displacement_correlation(mesh, seam.lower, seam.upper, u, mesh.x[seam.tip_right], E_prime, 15 * h, 0.8 * a);
    nodes = mesh.num_nodes();
  }
  double exact() const {
    const double pi = std::acos(-1.0);
    return sigma * std::sqrt(pi * a) * std::sqrt(1.0 / std::cos(pi * a / W));
  }
  int nodes = 0;
  double E_prime = 0, J_small = 0, J_large = 0, J_left = 0;
  DisplacementCorrelation dc;
};

// a/W = 0.1, H/W = 1.5 (tall enough that the height no longer changes K: Tada's tables), h = a/40
// at the tips. Tolerances:
//  - K from J (ring 0.03-0.06 m) within 2 % of Feddersen's sigma sqrt(pi a) sqrt(sec(pi a / W))
//    (Feddersen itself is within 0.3 % of the exact strip solution at a/W = 0.1);
//  - the two J domains within 2 % of each other (domain independence: equilibrium holds);
//  - displacement correlation (r from 15 h to 0.8 a) within 2.5 % of K from J, and 3 % of
//    Feddersen. It is the weaker of the two: it fits nodal openings, and linear triangles
//    under-represent the sqrt(r) field near the tip (K_app ~ K (1 - 0.2 h / r), about -1.5 % over
//    this range), while J is an energy integral away from the tip;
//  - the two tips within 1e-6 (symmetry).
TEST(Fracture, CentreCrackStressIntensity) {
  CentreCrackPlate plate;
  plate.solve();
  const double K = plate.exact();
  const double KJ = k_from_j(plate.J_large, plate.E_prime);
  std::printf("K Feddersen %.5g; J: %.5g (%+.2f%%), DC %.5g (%+.2f%%), J inner/outer ring %.5f, %d nodes\n", K, KJ,
              100 * (KJ / K - 1), plate.dc.K_Pa_sqrt_m, 100 * (plate.dc.K_Pa_sqrt_m / K - 1), plate.J_small / plate.J_large,
              plate.nodes);
  EXPECT_NEAR(KJ / K, 1.0, 0.02);
  EXPECT_NEAR(plate.dc.K_Pa_sqrt_m / K, 1.0, 0.03);
  EXPECT_NEAR(plate.dc.K_Pa_sqrt_m / KJ, 1.0, 0.025);
  EXPECT_NEAR(plate.J_small / plate.J_large, 1.0, 0.02);
  EXPECT_NEAR(plate.J_left / plate.J_large, 1.0, 1e-6);
}

// The opening stress on the crack line ahead of the tip against Westergaard's exact field of
// a centre crack, sigma_yy(a + r) = sigma (a + r) / sqrt(2 a r + r^2), scaled by Feddersen's
// width factor (a/W = 0.1: +1.3 %), at r = 0.5 a and 0.25 a (20 and 10 elements out): within
// 2 %. Constant-strain elements average the 1/sqrt(r) field over an element, so the point
// must lie 10 or more elements from the tip (at 5 elements the reading is 7 % low).
TEST(Fracture, OpeningStressAheadOfTheTipFollowsWestergaard) {
  CentreCrackPlate plate;
  plate.solve();
  const ElasticOperator elastic(plate.mesh, plate.material);
  const double pi = std::acos(-1.0), F = std::sqrt(1.0 / std::cos(pi * plate.a / plate.W));
  for (double r : {0.5 * plate.a, 0.25 * plate.a}) {
    const double s = opening_stress_at(plate.mesh, elastic, plate.u, plate.mesh.x[plate.seam.tip_right] + Eigen::Vector2d(r, 0));
    const double w = F * plate.sigma * (plate.a + r) / std::sqrt(2 * plate.a * r + r * r);
    std::printf("r = %.3f a: sigma_yy %.5g, Westergaard x F %.5g (%+.2f%%)\n", r / plate.a, s, w, 100 * (s / w - 1));
    EXPECT_NEAR(s / w, 1.0, 0.02) << r;
  }
  EXPECT_THROW(opening_stress_at(plate.mesh, elastic, plate.u, {2 * plate.W, 0.0}), InputError);
}

// For a crack on a symmetry axis of an orthotropic plate, K_I of a centre crack under remote
// tension is the isotropic sigma sqrt(pi a) (the width factor differs slightly); what changes
// is E'. The J and displacement-correlation values agree with it through crack_modulus_x, with
// the tolerances of the isotropic test.
TEST(Fracture, OrthotropicCrackUsesSihParisIrwinModulus) {
  EXPECT_NEAR(crack_modulus_x(isotropic(1e9, 0.3, 1, Plane::kStrain)), 1e9 / (1 - 0.09), 1e-3);
  EXPECT_NEAR(crack_modulus_x(isotropic(1e9, 0.3, 1, Plane::kStress)), 1e9, 1e-3);
  CentreCrackPlate plate;
  plate.material = orthotropic(4.0e9, 1.5e9, 0.0, 0.8e9, 1670);
  plate.solve();
  const double K = plate.exact(), KJ = k_from_j(plate.J_large, plate.E_prime);
  std::printf("orthotropic: K %.5g; J: %.5g (%+.2f%%), DC %.5g (%+.2f%%)\n", K, KJ, 100 * (KJ / K - 1), plate.dc.K_Pa_sqrt_m,
              100 * (plate.dc.K_Pa_sqrt_m / K - 1));
  EXPECT_NEAR(KJ / K, 1.0, 0.02);
  EXPECT_NEAR(plate.dc.K_Pa_sqrt_m / K, 1.0, 0.03);
  EXPECT_NEAR(plate.dc.K_Pa_sqrt_m / KJ, 1.0, 0.025);
}

}  // namespace
}  // namespace granlab::continuum

namespace granlab::continuum {
namespace {

// Patch test through the static solver: on an irregular mesh (interior nodes moved by up to
// 0.03 m on cells of 0.2 x 0.17 m, both patterns, an orthotropic law with C12 != 0 and a crossed-pattern isotropic
// one), boundary displacements u = a + G x and no load elsewhere give back the uniform strain
// sym(G) in every element. Tolerance 1e-12 absolute on strains of order 0.1: the sparse LDL^T
// solve of a small, well-conditioned system leaves round-off of order 1e-15.
TEST(StaticPatch, UniformStrainReproducedExactlyOnIrregularMesh) {
  for (Pattern pattern : {Pattern::kUnionJack, Pattern::kCrossed}) {
    Mesh m = rectangle(2.0, 1.0, 10, 6, pattern);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jiggle(-0.03, 0.03);
    auto on_edge = [](const Eigen::Vector2d& p) { return p.x() < 1e-9 || p.x() > 2 - 1e-9 || p.y() < 1e-9 || p.y() > 1 - 1e-9; };
    for (auto& p : m.x)
      if (!on_edge(p)) p += Eigen::Vector2d(jiggle(rng), jiggle(rng));
    for (const PlaneElasticity& mat : {orthotropic(3.0e9, 2.0e9, 0.4e9, 0.7e9, 1.0), isotropic(2.92e9, 0.27, 1670, Plane::kStrain)}) {
      const ElasticOperator op(m, mat);
      Eigen::Matrix2d G;
      G << 0.03, -0.02, 0.05, 0.01;
      std::vector<std::pair<int, double>> prescribed;
      for (int n = 0; n < m.num_nodes(); ++n)
        if (on_edge(m.x[n])) {
          const Eigen::Vector2d un = Eigen::Vector2d(0.001, -0.002) + G * m.x[n];
          prescribed.emplace_back(2 * n, un.x());
          prescribed.emplace_back(2 * n + 1, un.y());
        }
      const Vec u = solve_static(op, prescribed, Vec::Zero(m.num_dofs()));
      const Eigen::Vector3d eps(G(0, 0), G(1, 1), G(0, 1) + G(1, 0));
      double worst = 0.0;
      for (int e = 0; e < static_cast<int>(m.tri.size()); ++e) worst = std::max(worst, (op.strain(e, u) - eps).cwiseAbs().maxCoeff());
      EXPECT_LT(worst, 1e-12) << mat.description;
    }
  }
}

}  // namespace
}  // namespace granlab::continuum
