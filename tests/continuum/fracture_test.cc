// Stress intensity of a centre crack under remote tension: the J-integral and displacement
// correlation against K_I = sigma sqrt(pi a) sqrt(sec(pi a / W)) (Feddersen).
#include "continuum/fracture.h"

#include <gtest/gtest.h>

#include <cmath>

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
    dc = displacement_correlation(mesh, seam.lower, seam.upper, u, mesh.x[seam.tip_right], E_prime, 10 * h, 0.8 * a);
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

// a/W = 0.1, H/W = 1.5, h = a/40 at the tips. J (rings 0.01-0.03 and 0.03-0.06 m around the
// tip) within 3% of Feddersen, displacement correlation (r from 10 h to 0.8 a) within 5%, the
// two J domains within 2% of each other, the two tips within 1e-6 (symmetry).
TEST(Fracture, CentreCrackStressIntensity) {
  CentreCrackPlate plate;
  plate.solve();
  const double K = plate.exact();
  const double KJ = k_from_j(plate.J_large, plate.E_prime);
  std::printf("K Feddersen %.5g; J: %.5g (%+.2f%%), DC %.5g (%+.2f%%), J inner/outer ring %.5f, %d nodes\n", K, KJ,
              100 * (KJ / K - 1), plate.dc.K_Pa_sqrt_m, 100 * (plate.dc.K_Pa_sqrt_m / K - 1), plate.J_small / plate.J_large,
              plate.nodes);
  EXPECT_NEAR(KJ / K, 1.0, 0.03);
  EXPECT_NEAR(plate.dc.K_Pa_sqrt_m / K, 1.0, 0.05);
  EXPECT_NEAR(plate.J_small / plate.J_large, 1.0, 0.02);
  EXPECT_NEAR(plate.J_left / plate.J_large, 1.0, 1e-6);
}

// For a crack on a symmetry axis of an orthotropic plate, K_I of a centre crack under remote
// tension is the isotropic sigma sqrt(pi a) (the width factor differs slightly: 3%); what changes
// is E'. The J and displacement-correlation values agree with it through crack_modulus_x.
TEST(Fracture, OrthotropicCrackUsesSihParisIrwinModulus) {
  EXPECT_NEAR(crack_modulus_x(isotropic(1e9, 0.3, 1, Plane::kStrain)), 1e9 / (1 - 0.09), 1e-3);
  EXPECT_NEAR(crack_modulus_x(isotropic(1e9, 0.3, 1, Plane::kStress)), 1e9, 1e-3);
  CentreCrackPlate plate;
  plate.material = orthotropic(4.0e9, 1.5e9, 0.0, 0.8e9, 1670);
  plate.solve();
  const double K = plate.exact(), KJ = k_from_j(plate.J_large, plate.E_prime);
  std::printf("orthotropic: K %.5g; J: %.5g (%+.2f%%), DC %.5g (%+.2f%%)\n", K, KJ, 100 * (KJ / K - 1), plate.dc.K_Pa_sqrt_m,
              100 * (plate.dc.K_Pa_sqrt_m / K - 1));
  EXPECT_NEAR(KJ / K, 1.0, 0.03);
  EXPECT_NEAR(plate.dc.K_Pa_sqrt_m / K, 1.0, 0.05);
}

}  // namespace
}  // namespace granlab::continuum
