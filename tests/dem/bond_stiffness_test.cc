// The strip model's stiffness integrals (docs/physics.md section 2): the paper's closed forms
// against GSL adaptive quadrature, and the quadrature against an independent rule.
#include "dem/bond_stiffness.h"

#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace granlab::dem;

namespace {

// Independent check: GSL's doubly adaptive CQUAD rule on the same integrands.
double cquad(const BondGeometry& g, int power) {
  struct P {
    const BondGeometry* g;
    int power;
  } par{&g, power};
  gsl_function f{[](double y, void* v) {
                   const auto* p = static_cast<P*>(v);
                   return (p->power ? y * y : 1.0) / strip_length(*p->g, y);
                 },
                 &par};
  gsl_integration_cquad_workspace* ws = gsl_integration_cquad_workspace_alloc(200);
  double r = 0, err = 0;
  std::size_t nev = 0;
  gsl_integration_cquad(&f, g.c, g.b, 0.0, 1e-13, ws, &r, &err, &nev);
  gsl_integration_cquad_workspace_free(ws);
  return 2.0 * r;
}

}  // namespace

TEST(BondStiffness, PaperValuesFromPhysicsNote) {
  // a = 1.0625, alpha = 0.5, beta = 0.0125, R = 1: K_n/E_b = 5.1634924981,
  // K_r/(E_b R^2) = 0.3181683594 (docs/physics.md section 2, 10 digits).
  const double R = 1.0;
  const BondGeometry g{R, R, 2.0 * 1.0625 * R, 0.5 * R, 0.0125 * R};
  const StripIntegrals cf = strip_integrals_closed_form(g);
  EXPECT_NEAR(cf.inv_length, 5.1634924981, 1e-9);
  EXPECT_NEAR(cf.y2_inv_length, 0.3181683594, 1e-9);
}

TEST(BondStiffness, ClosedFormAgreesWithQuadratureTo1e10) {
  for (double a : {1.0005, 1.01, 1.0625, 1.125, 1.5})
    for (double alpha : {0.2, 0.5, 0.9, 1.0})
      for (double beta : {0.0, 0.0125, 0.1, 0.19}) {
        if (beta >= alpha) continue;
        const double R = 1e-3;
        const BondGeometry g{R, R, 2 * a * R, alpha * R, beta * R};
        const StripIntegrals cf = strip_integrals_closed_form(g);
        const StripIntegrals q = strip_integrals_quadrature(g);
        EXPECT_NEAR(q.inv_length / cf.inv_length - 1.0, 0.0, 1e-10) << a << " " << alpha << " " << beta;
        EXPECT_NEAR(q.y2_inv_length / cf.y2_inv_length - 1.0, 0.0, 1e-10) << a << " " << alpha << " " << beta;
      }
}

TEST(BondStiffness, UnequalRadiiQuadratureAgreesWithIndependentRule) {
  for (double ratio : {1.5, 3.0, 10.0}) {
    const double Ri = 1e-3, Rj = ratio * Ri;
    const BondGeometry g{Ri, Rj, Ri + Rj + 0.1e-3, 0.5 * Ri, 0.0125 * Ri};
    const StripIntegrals q = strip_integrals_quadrature(g);
    EXPECT_NEAR(q.inv_length / cquad(g, 0) - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(q.y2_inv_length / cquad(g, 2) - 1.0, 0.0, 1e-10);
  }
}

TEST(BondStiffness, UnequalRadiiTendToTheClosedForm) {
  // Continuity at Ri -> Rj: the quadrature path with Rj = R (1 + 1e-9) matches the closed form.
  const double R = 1e-3;
  const BondGeometry eq{R, R, 2.1 * R, 0.5 * R, 0.0125 * R};
  BondGeometry ne = eq;
  ne.Rj = R * (1 + 1e-9);
  ne.d0 = eq.d0 + 1e-9 * R;
  const StripIntegrals a = strip_integrals_closed_form(eq), b = strip_integrals(ne);
  EXPECT_NEAR(b.inv_length / a.inv_length - 1.0, 0.0, 1e-7);
}

TEST(BondStiffness, TouchingPairIsBoundedByTheCrack) {
  // As a -> 1 with a crack, K_n/E_b ~ 2/theta_c (docs/physics.md section 2): strips near y = c
  // have L ~ c^2/R, so the integral is dominated by 2 R / c.
  const double R = 1.0, beta = 0.001;
  const BondGeometry g{R, R, 2.0 * (1.0 + 1e-9) * R, 0.5 * R, beta * R};
  const StripIntegrals q = strip_integrals_quadrature(g);
  EXPECT_NEAR(q.inv_length * std::asin(beta) / 2.0, 1.0, 0.01);
}

TEST(BondStiffness, ShearToTensionRatioIsGOverE) {
  const double R = 1e-3;
  const BondStiffness s = bond_stiffness({R, R, 2.1 * R, 0.5 * R, 0.0125 * R}, 2e10, 0.25);
  EXPECT_NEAR(s.ks / s.kn, 1.0 / 2.5, 1e-14);
}

TEST(BondStiffness, RejectsImpossibleGeometry) {
  const double R = 1e-3;
  EXPECT_THROW(strip_integrals({R, R, 1.9 * R, 0.5 * R, 0.0}), std::invalid_argument);      // overlap
  EXPECT_THROW(strip_integrals({R, R, 2.1 * R, 0.5 * R, 0.6 * R}), std::invalid_argument);  // c > b
  EXPECT_THROW(strip_integrals({R, R, 2.1 * R, 1.1 * R, 0.0}), std::invalid_argument);      // b > R
}
