#include "calibrate/lattice.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "temp_file.h"

namespace granlab::calibrate {
namespace {

using testing::input_error_of;
using testing::TempFile;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Energy per unit area of the square lattice under a homogeneous deformation gradient F with a
// uniform particle rotation phi, from the bond kinematics of docs/physics.md section 3 (exact, not
// linearised): one x-bond and one y-bond per cell of area s^2.
double cell_energy_density(const SquareLattice& l, const double F[2][2], double phi) {
  double U = 0.0;
  const double dirs[2][2] = {{1.0, 0.0}, {0.0, 1.0}};
  for (const auto& e : dirs) {
    const double dx = l.spacing_m * (F[0][0] * e[0] + F[0][1] * e[1]);
    const double dy = l.spacing_m * (F[1][0] * e[0] + F[1][1] * e[1]);
    const double d = std::hypot(dx, dy);
    const double omega = std::atan2(dy, dx), omega0 = std::atan2(e[1], e[0]);
    const double u_n = d - l.spacing_m;
    const double u_s = 2.0 * l.radius_m * (omega - omega0) - 2.0 * l.radius_m * phi;
    U += 0.5 * l.k_n_Pa * u_n * u_n + 0.5 * l.k_s_Pa * u_s * u_s;  // dpsi = 0: uniform phi
  }
  return U / (l.spacing_m * l.spacing_m);
}

// Rotations relaxed: U is quadratic in phi (u_s is linear in it), so three evaluations give
// its minimum exactly: phi* = -U'(0) / U''(0).
double relaxed_energy_density(const SquareLattice& l, const double F[2][2]) {
  const double h = 1e-3;
  const double Um = cell_energy_density(l, F, -h), U0 = cell_energy_density(l, F, 0.0),
               Up = cell_energy_density(l, F, h);
  const double phi = -((Up - Um) / (2 * h)) / ((Up - 2 * U0 + Um) / (h * h));
  return cell_energy_density(l, F, phi);
}

// The analytic long-wave stiffness agrees with the second derivatives of the lattice energy
// (central differences at strain 1e-5, so 1e-6 relative).
TEST(SquareLattice, LongWaveStiffnessMatchesBondEnergy) {
  const SquareLattice l{2.2e-3, 1.0e-3, 5.16e9, 2.1e9, 3.0e3};
  const PlaneStiffness C = square_lattice_long_wave(l);
  const double h = 1e-5;
  auto W = [&](double exx, double eyy, double gamma) {
    const double F[2][2] = {{1.0 + exx, 0.5 * gamma}, {0.5 * gamma, 1.0 + eyy}};
    return relaxed_energy_density(l, F);
  };
  const double W0 = W(0, 0, 0);
  const double C11 = (W(h, 0, 0) - 2 * W0 + W(-h, 0, 0)) / (h * h);
  const double C22 = (W(0, h, 0) - 2 * W0 + W(0, -h, 0)) / (h * h);
  const double C66 = (W(0, 0, h) - 2 * W0 + W(0, 0, -h)) / (h * h);
  const double C12 = (W(h, h, 0) - W(h, -h, 0) - W(-h, h, 0) + W(-h, -h, 0)) / (4 * h * h);
  EXPECT_LT(rel(C.C11_Pa, C11), 1e-4);
  EXPECT_LT(rel(C.C22_Pa, C22), 1e-4);
  EXPECT_LT(rel(C.C66_Pa, C66), 1e-4);
  EXPECT_LT(std::abs(C12), 1e-4 * C.C11_Pa);
  EXPECT_EQ(C.C12_Pa, 0.0);
  // Touching disks: C66 = k_s / 2.
  EXPECT_DOUBLE_EQ(square_lattice_long_wave({2e-3, 1e-3, 1.0, 1.0, 0.0}).C66_Pa, 0.5);
  EXPECT_NEAR(square_lattice_density({2e-3, 1e-3, 1, 1, 0}, 2650.0), 2650.0 * M_PI / 4.0, 1e-9);
}

std::vector<LatticeMeasurement> lattice_rows(const PlaneStiffness& C, const std::vector<double>& rho,
                                             std::optional<double> eps = std::nullopt) {
  std::vector<LatticeMeasurement> rows;
  for (double r : rho) {
    LatticeMeasurement m{std::sqrt(C.C11_Pa / r), std::sqrt(C.C22_Pa / r), std::sqrt(C.C66_Pa / r), r,
                         std::nullopt, std::nullopt};
    if (eps) {
      m.strain_yy = *eps;
      m.stress_xx_Pa = C.C12_Pa * *eps;
      *eps *= 1.7;  // a different strain each test
    }
    rows.push_back(m);
  }
  return rows;
}

// The fit recovers known C from exact synthetic speeds (1e-8 relative), densities differing per row.
TEST(LatticeFit, RecoversKnownStiffness) {
  const PlaneStiffness C{1.2e9, 0.9e9, 0.15e9, 0.4e9};
  const LatticeFit f = fit_lattice(lattice_rows(C, {2000.0, 2050.0, 1980.0}, 1e-4));
  ASSERT_TRUE(f.C11_Pa && f.C22_Pa && f.C66_Pa && f.C12_Pa);
  EXPECT_LT(rel(f.C11_Pa->value, C.C11_Pa), 1e-8);
  EXPECT_LT(rel(f.C22_Pa->value, C.C22_Pa), 1e-8);
  EXPECT_LT(rel(f.C66_Pa->value, C.C66_Pa), 1e-8);
  EXPECT_LT(rel(f.C12_Pa->value, C.C12_Pa), 1e-8);
  EXPECT_EQ(f.n_static_tests, 3);

  // From the analytic lattice, C12 = 0 measured by a static test is recovered as 0.
  const SquareLattice l{2.2e-3, 1e-3, 5.16e9, 2.1e9, 0.0};
  const LatticeFit g =
      fit_lattice(lattice_rows(square_lattice_long_wave(l), {square_lattice_density(l, 2650.0)}, 1e-4));
  ASSERT_TRUE(g.C12_Pa && g.C66_Pa);
  EXPECT_NEAR(g.C12_Pa->value, 0.0, 1e-9 * l.k_n_Pa);
  EXPECT_LT(rel(g.C66_Pa->value, square_lattice_long_wave(l).C66_Pa), 1e-8);
}

TEST(LatticeFit, WithoutStaticTestC12IsAbsent) {
  const LatticeFit f = fit_lattice(lattice_rows({1e9, 1e9, 0, 0.3e9}, {2000.0}));
  EXPECT_FALSE(f.C12_Pa);
  EXPECT_TRUE(f.C11_Pa && f.C66_Pa);
  bool said = false;
  for (const auto& d : f.summary.diagnostics) said = said || d.find("C12") != std::string::npos;
  EXPECT_TRUE(said);
}

// With measured scatter the standard error of C66 is the error of the mean propagated:
// C = rho c^2, sigma_C ~ 2 C sigma_c / (c sqrt(n)) for a common density.
TEST(LatticeFit, SigmaFromSpread) {
  std::vector<LatticeMeasurement> rows;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.01);
  for (int i = 0; i < 10; ++i) rows.push_back({800 * (1 + g(rng)), 700 * (1 + g(rng)), 450 * (1 + g(rng)), 2000, std::nullopt, std::nullopt});
  const LatticeFit f = fit_lattice(rows);
  ASSERT_TRUE(f.C66_Pa && f.C66_Pa->sigma);
  double m = 0, s = 0;
  for (const auto& r : rows) m += r.c_s_m_s;
  m /= rows.size();
  for (const auto& r : rows) s += (r.c_s_m_s - m) * (r.c_s_m_s - m);
  const double sd = std::sqrt(s / (rows.size() - 1));
  EXPECT_LT(rel(*f.C66_Pa->sigma, 2 * 2000 * m * sd / std::sqrt(10.0)), 1e-3);
}

TEST(LatticeFit, ZeroShearSpeedIsADiagnostic) {
  const LatticeFit f = fit_lattice({{800, 700, 0, 2000, std::nullopt, std::nullopt}});
  EXPECT_FALSE(f.C66_Pa);
  EXPECT_TRUE(f.C11_Pa);
  EXPECT_FALSE(f.summary.diagnostics.empty());
}

TEST(LatticeCsv, ReadsOptionalStaticColumns) {
  TempFile f("c_lx_m_s,c_ly_m_s,c_s_m_s,rho_bulk_kg_m3,strain_yy,stress_xx_Pa\n"
             "800,700,450,2000,1e-4,1e4\n810,705,455,2010,,\n");
  const LatticeData d = read_lattice_csv(f.path());
  ASSERT_EQ(d.rows.size(), 2u);
  EXPECT_TRUE(d.rows[0].strain_yy);
  EXPECT_FALSE(d.rows[1].strain_yy);

  TempFile half("c_lx_m_s,c_ly_m_s,c_s_m_s,rho_bulk_kg_m3,strain_yy,stress_xx_Pa\n800,700,450,2000,1e-4,\n");
  const std::string m = input_error_of([&] { read_lattice_csv(half.path()); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;

  TempFile lonely("c_lx_m_s,c_ly_m_s,c_s_m_s,rho_bulk_kg_m3,strain_yy\n800,700,450,2000,1e-4\n");
  EXPECT_NE(input_error_of([&] { read_lattice_csv(lonely.path()); }).find("stress_xx_Pa"),
            std::string::npos);
}

TEST(LatticeCsv, ShippedExampleFits) {
  const LatticeData d = read_lattice_csv(std::string(GRANLAB_CALIBRATE_DATA_DIR) + "/lattice_waves.csv");
  const LatticeFit f = fit_lattice(d.rows);
  EXPECT_TRUE(f.C11_Pa && f.C22_Pa && f.C66_Pa && f.C12_Pa);
}

}  // namespace
}  // namespace granlab::calibrate
