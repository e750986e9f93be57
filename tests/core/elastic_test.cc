// The shared elastic relations against their definitions: Eqs. 2-3 and their inverse are one
// another's inverse, and the plane stiffness matrices are Hooke's law in Lame form.
#include "core/elastic.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace granlab::elastic {
namespace {

TEST(Elastic, SpeedsAndConstantsAreInverses) {
  for (double nu : {-0.5, 0.0, 0.18, 0.25, 0.45}) {
    const double E_over_rho = 1.7e7;
    const double cl = longitudinal_speed(E_over_rho, nu), cs = shear_speed(E_over_rho, nu);
    ASSERT_TRUE(speeds_admissible(cl, cs));
    const IsotropicConstants k = isotropic_from_speeds(cl, cs);
    EXPECT_NEAR(k.nu, nu, 1e-12) << nu;                               // round-off of a few operations
    EXPECT_NEAR(k.E_over_rho_m2_s2 / E_over_rho, 1.0, 1e-12) << nu;
  }
}

TEST(Elastic, SpeedRatioAtOrBelowTwoOverRootThreeIsNoSolid) {
  EXPECT_FALSE(speeds_admissible(1.0, 0.9));
  // The bound c_s = c_l sqrt(3) / 2 (nu = -1), just above and just below.
  EXPECT_FALSE(speeds_admissible(2.0, std::sqrt(3.0) * (1 + 1e-7)));
  EXPECT_TRUE(speeds_admissible(2.0, std::sqrt(3.0) * (1 - 1e-7)));
  EXPECT_FALSE(speeds_admissible(1.0, 0.0));
  EXPECT_TRUE(speeds_admissible(2.0, 1.0));
}

TEST(Elastic, PlaneStrainStiffnessIsLameForm) {
  const double E = 10e9, nu = 0.25;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const Eigen::Matrix3d C = plane_strain_stiffness(E, nu);
  EXPECT_NEAR(C(0, 0) / (lambda + 2 * mu), 1.0, 1e-14);
  EXPECT_NEAR(C(0, 1) / lambda, 1.0, 1e-14);
  EXPECT_NEAR(C(2, 2) / mu, 1.0, 1e-14);
  EXPECT_EQ(C(0, 2), 0.0);
  EXPECT_NEAR(uniaxial_strain_modulus(E, nu) / C(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(shear_modulus(E, nu) / mu, 1.0, 1e-14);
}

TEST(Elastic, PlaneStressStiffnessInvertsToTheUniaxialCompliance) {
  const double E = 3e9, nu = 0.3;
  const Eigen::Matrix3d S = plane_stress_stiffness(E, nu).inverse();
  EXPECT_NEAR(S(0, 0) * E, 1.0, 1e-12);        // e_xx = s_xx / E
  EXPECT_NEAR(-S(0, 1) * E, nu, 1e-12);        // e_yy = -nu s_xx / E
  EXPECT_NEAR(S(2, 2) * shear_modulus(E, nu), 1.0, 1e-12);  // gamma = tau / G
  EXPECT_NEAR(plane_strain_modulus(E, nu), E / (1 - nu * nu), 0.0);
}

}  // namespace
}  // namespace granlab::elastic
