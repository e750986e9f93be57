// The bond law of dem/bond_law.h against calculus, and its specialisations against it: on a
// lattice whose bonds all differ (random positions, radii, rotations and stiffnesses),
//   - the gradients are the derivatives of the strains (central differences, 1e-7 relative);
//   - the load is minus the gradient of the energy (central differences, 1e-7 relative);
//   - the block is the Jacobian of the load at the stress-free state (1e-6 relative): it is
//     the material stiffness, without the geometric term (the load over d) a strained bond adds;
//   - the stable step's matrix-free operator is the assembled M^-1/2 K M^-1/2 (1e-13);
//   (the static factor's rank updates, bond_block of a stiffness change, are held to a fresh
//   factorisation by tests/dem/static_factor_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/bond_force_scalar.h"
#include "dem/bond_law.h"
#include "dem/linear_stiffness.h"
#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

// A lattice with every bond different, particles rotated and displaced a little so that all
// three strains are non-zero, and rolling stiffnesses spread out.
World strained_lattice(bool strained = true) {
  World w = random_lattice(11, 5, 6);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < w.p.size() && strained; ++k) {
    w.p.x[k] += 2e-6 * u(rng), w.p.y[k] += 2e-6 * u(rng), w.p.phi[k] = 1e-3 * u(rng);
  }
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    w.bonds.kr[k] *= 1.0 + 0.5 * u(rng);
    const double dx = w.p.x[w.bonds.j[k]] - w.p.x[w.bonds.i[k]], dy = w.p.y[w.bonds.j[k]] - w.p.y[w.bonds.i[k]];
    w.bonds.theta[k] = std::atan2(dy, dx);  // current, as a force evaluation leaves it
    w.bonds.ux[k] = std::cos(w.bonds.theta[k]), w.bonds.uy[k] = std::sin(w.bonds.theta[k]);
  }
  return w;
}

// The dof a of bond k moved by h (x, y or phi of i or j), theta kept current.
World moved(const World& w0, std::size_t k, int a, double h) {
  World w = w0;
  const int q = a < 3 ? w.bonds.i[k] : w.bonds.j[k];
  double* v[3] = {&w.p.x[q], &w.p.y[q], &w.p.phi[q]};
  *v[a % 3] += h;
  detail::BondArrays arr = detail::bond_arrays(w.p, w.bonds);
  detail::bond_pose(arr, k);  // advances theta through the turn of the bond line
  return w;
}

double step_of(int a) { return a % 3 == 2 ? 1e-7 : 1e-10; }  // rad, m

BondLoad load_at(World w, std::size_t k) {
  detail::BondArrays arr = detail::bond_arrays(w.p, w.bonds);
  return bond_load(detail::bond_pose(arr, k), w.bonds.kn[k], w.bonds.ks[k], w.bonds.kr[k]);
}

// The generalised forces on (x_i, y_i, phi_i, x_j, y_j, phi_j): minus dU/dq.
double load_entry(const BondLoad& L, int a) {
  const double g[6] = {-L.Fx, -L.Fy, L.Ti, L.Fx, L.Fy, L.Tj};
  return g[a];
}

}  // namespace

TEST(BondLaw, GradientsAreTheDerivativesOfTheStrains) {
  const World w = strained_lattice();
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    const BondGradients g = bond_gradients(w.p, w.bonds, k);
    for (int a = 0; a < 6; ++a) {
      const double h = step_of(a);
      const World up = moved(w, k, a, h), down = moved(w, k, a, -h);
      const BondStrain su = bond_strain(up.p, up.bonds, k), sd = bond_strain(down.p, down.bonds, k);
      const double scale = std::abs(g.gs[2]) + std::abs(g.gs[5]) + 1.0;  // the largest entries
      EXPECT_NEAR((su.u_n - sd.u_n) / (2 * h), g.gn[a], 1e-7 * scale) << k << " " << a;
      EXPECT_NEAR((su.u_s - sd.u_s) / (2 * h), g.gs[a], 1e-7 * scale) << k << " " << a;
      EXPECT_NEAR((su.dpsi - sd.dpsi) / (2 * h), g.gr[a], 1e-7 * scale) << k << " " << a;
    }
  }
}

TEST(BondLaw, LoadIsMinusTheGradientOfTheEnergy) {
  const World w = strained_lattice();
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    const BondLoad L = load_at(w, k);
    const double scale = std::abs(L.Fx) + std::abs(L.Fy) + std::abs(L.Ti) / w.p.r[w.bonds.i[k]];
    for (int a = 0; a < 6; ++a) {
      const double h = step_of(a);
      const World up = moved(w, k, a, h), down = moved(w, k, a, -h);
      const Bonds& b = w.bonds;
      const double dU = (bond_energy(bond_strain(up.p, up.bonds, k), b.kn[k], b.ks[k], b.kr[k]) -
                         bond_energy(bond_strain(down.p, down.bonds, k), b.kn[k], b.ks[k], b.kr[k])) / (2 * h);
      const double tol = 1e-7 * scale * (a % 3 == 2 ? w.p.r[b.i[k]] : 1.0);
      EXPECT_NEAR(-dU, load_entry(L, a), tol) << k << " " << a;
    }
  }
}

TEST(BondLaw, BlockIsTheJacobianOfTheLoadAtTheStressFreeState) {
  const World w = strained_lattice(false);
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    const BondBlock B = linear_bond_block(w.p, w.bonds, k);
    double scale = 0;
    for (auto& row : B.K)
      for (double v : row) scale = std::max(scale, std::abs(v));
    for (int c = 0; c < 6; ++c) {
      const double h = step_of(c);
      const BondLoad up = load_at(moved(w, k, c, h), k), down = load_at(moved(w, k, c, -h), k);
      for (int a = 0; a < 6; ++a) {
        // K = d(grad U)/dq, grad U minus the generalised forces.
        const double dG = -(load_entry(up, a) - load_entry(down, a)) / (2 * h);
        EXPECT_NEAR(dG, B.K[a][c], 1e-6 * scale) << k << " " << a << " " << c;
      }
    }
  }
}

TEST(BondLaw, MatrixFreeStableStepOperatorIsTheAssembledOne) {
  const World w = strained_lattice();
  const Eigen::SparseMatrix<double> A = scaled_bond_stiffness(w.p, w.bonds);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(A.cols());
    for (Eigen::Index r = 0; r < x.size(); ++r) x[r] = nd(rng);
    const Eigen::VectorXd y_ref = A * x;
    const Eigen::VectorXd y = detail::apply_scaled_bond_operator(w.p, w.bonds, x);
    EXPECT_LE((y - y_ref).norm(), 1e-13 * y_ref.norm());
  }
}

TEST(BondLaw, BlockIsLinearInTheStiffnesses) {
  const World w = strained_lattice();
  const std::size_t k = 7;
  const BondGradients g = bond_gradients(w.p, w.bonds, k);
  const Bonds& b = w.bonds;
  const BondBlock whole = bond_block(g, b.kn[k], b.ks[k], b.kr[k]);
  const BondBlock n = bond_block(g, b.kn[k], 0, 0), s = bond_block(g, 0, b.ks[k], 0), r = bond_block(g, 0, 0, b.kr[k]);
  for (int a = 0; a < 6; ++a)
    for (int c = 0; c < 6; ++c)
      EXPECT_NEAR(whole.K[a][c], n.K[a][c] + s.K[a][c] + r.K[a][c], 1e-15 * std::abs(whole.K[a][a] + whole.K[c][c]));
}
