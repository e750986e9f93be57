// The crack-growth law on one bond (docs/physics.md section 4), against the analytic strip
// formulas: at fixed stretch u of a pure-tension bond, K_I(c) = E_b u sqrt(pi c) / L(c).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/bond_kernel.h"
#include "dem/crack_growth.h"
#include "dem/world.h"

using namespace granlab::dem;

namespace {

constexpr double R = 1e-3;

World two_disks(double gap) {
  World w;
  w.p.add(0.0, 0.0, R, 2650);
  w.p.add(2 * R + gap, 0.0, R, 2650);
  add_bond(w, 0, 1);
  return w;
}

double K_I(const World& w, double c, double u) {
  BondGeometry g = bond_geometry(w, 0);
  return w.material.E_Pa * u * std::sqrt(M_PI * c) / strip_length(g, c);
}

// Stretch the bond by u (no rotation) and apply the law once.
std::size_t stretch_and_evolve(World& w, const BondEvolution& ev, double u, double& released) {
  w.p.x[1] = w.bonds.d0[0] + u;
  EvolutionStep step;
  ev.update(w, 0.0, step);
  released += step.released_J;
  return step.broke;
}

}  // namespace

TEST(CrackGrowth, OnsetGrowthAndBreakOfOneBondFollowTheStripFormulas) {
  // A small gap (10 um for R = 1 mm, beta = 0.0125) makes K_I(c) at fixed stretch rise from
  // c0 and fall again below K_Ic before the bond edge: stable, partial growth.
  World w = two_disks(1e-5);
  const BondMaterial& m = w.material;
  const BondGeometry g0 = bond_geometry(w, 0);
  const double c0 = g0.c, b = g0.b;
  const double u_onset = m.K_Ic_Pa_sqrt_m * strip_length(g0, c0) / (m.E_Pa * std::sqrt(M_PI * c0));
  const double u_break = m.K_Ic_Pa_sqrt_m * strip_length(g0, b) / (m.E_Pa * std::sqrt(M_PI * b));
  ASSERT_GT(u_break, u_onset);

  CrackLog log;
  const BondEvolution ev = make_crack_growth(CrackLaw{}, &log, false);
  double released = 0;
  EXPECT_EQ(stretch_and_evolve(w, ev, u_onset * (1 - 1e-9), released), 0u);
  EXPECT_EQ(w.bonds.c[0], c0);  // just below the onset: nothing
  EXPECT_EQ(stretch_and_evolve(w, ev, u_onset * (1 + 1e-9), released), 0u);
  ASSERT_GT(w.bonds.c[0], c0);  // just above: the crack jumps to the far root of K_I = K_Ic
  EXPECT_NEAR(K_I(w, w.bonds.c[0], u_onset), m.K_Ic_Pa_sqrt_m, 1e-6 * m.K_Ic_Pa_sqrt_m);
  for (int q = 1; q < 50; ++q) {  // on the way it held everywhere
    const double c = c0 + (w.bonds.c[0] - c0) * q / 50.0;
    EXPECT_GE(K_I(w, c, u_onset * (1 + 1e-9)), m.K_Ic_Pa_sqrt_m);
  }
  EXPECT_GT(released, 0);

  // Slowly increasing stretch: the crack follows K_I(c(u), u) = K_Ic, never shrinks, and the
  // stiffness follows c.
  double c_prev = w.bonds.c[0];
  bool broke = false;
  double u_at_break = 0;
  const int n = 400;
  for (int q = 1; q <= n && !broke; ++q) {
    const double u = u_onset + (1.2 * u_break - u_onset) * q / n;
    if (stretch_and_evolve(w, ev, u, released)) {
      broke = true;
      u_at_break = u;
      break;
    }
    EXPECT_GE(w.bonds.c[0], c_prev);
    if (w.bonds.c[0] > c_prev) {
      EXPECT_NEAR(K_I(w, w.bonds.c[0], u), m.K_Ic_Pa_sqrt_m, 1e-6 * m.K_Ic_Pa_sqrt_m);
    }
    c_prev = w.bonds.c[0];
    BondGeometry g = g0;
    g.c = w.bonds.c[0];
    EXPECT_DOUBLE_EQ(w.bonds.kn[0], bond_stiffness(g, m.E_Pa, m.nu).kn);
  }
  ASSERT_TRUE(broke);
  EXPECT_EQ(w.bonds.broken[0], 1);
  // It breaks at the first stretch step past u_break (the crack reached b).
  EXPECT_GE(u_at_break, u_break);
  EXPECT_LT(u_at_break, u_break + (1.2 * u_break - u_onset) / n + 1e-18);
  ASSERT_EQ(log.breaks.size(), 1u);
  EXPECT_EQ(log.breaks[0].mode, BreakMode::Tension);
  EXPECT_NEAR(log.breaks[0].x_m, 0.5 * w.bonds.d0[0], 1e-3 * R);
  EXPECT_GT(log.growth_events, 10u);
}

TEST(CrackGrowth, LargeGapBondIsBrittle) {
  // Gap 0.1 mm: K_I stays above K_Ic up to b once growth starts, the bond breaks at onset.
  World w = two_disks(1e-4);
  const BondGeometry g0 = bond_geometry(w, 0);
  const double u_onset = w.material.K_Ic_Pa_sqrt_m * strip_length(g0, g0.c) / (w.material.E_Pa * std::sqrt(M_PI * g0.c));
  const BondEvolution ev = make_crack_growth(CrackLaw{}, nullptr, false);
  double released = 0;
  EXPECT_EQ(stretch_and_evolve(w, ev, u_onset * (1 - 1e-9), released), 0u);
  EXPECT_EQ(stretch_and_evolve(w, ev, u_onset * (1 + 1e-9), released), 1u);
  // Released: the whole strain energy of the bond at that stretch.
  EXPECT_NEAR(released, 0.5 * w.bonds.kn[0] * std::pow(u_onset * (1 + 1e-9), 2), 1e-9 * released);
}

TEST(CrackGrowth, NeverGrowsInCompression) {
  World w = two_disks(1e-5);
  const BondEvolution ev = make_crack_growth(CrackLaw{}, nullptr, false);
  double released = 0;
  const double c0 = w.bonds.c[0];
  EXPECT_EQ(stretch_and_evolve(w, ev, -1e-7, released), 0u);  // ~100x the tensile onset
  EXPECT_EQ(w.bonds.c[0], c0);
  EXPECT_EQ(released, 0.0);
}

TEST(CrackGrowth, BendingLoadsOneTip) {
  // Pure rolling dpsi: one tip in tension, sigma_tip = E c |dpsi| / L(c).
  World w = two_disks(1e-4);
  const BondGeometry g = bond_geometry(w, 0);
  const BondStrain s{0, 0, 1e-6};
  const TipState t = tip_state(g, w.material, s, CrackLaw{});
  EXPECT_NEAR(t.sigma_tip_Pa, w.material.E_Pa * g.c * 1e-6 / strip_length(g, g.c), 1e-9 * t.sigma_tip_Pa);
  EXPECT_NEAR(t.K_I, t.sigma_tip_Pa * std::sqrt(M_PI * g.c), 1e-12 * t.K_I);
}

TEST(CrackGrowth, MixedModeLawAddsShear) {
  World w = two_disks(1e-4);
  const BondGeometry g = bond_geometry(w, 0);
  const BondStrain s{1e-9, 2e-9, 0};
  CrackLaw mixed;
  mixed.m_II = 0.5;
  const TipState t1 = tip_state(g, w.material, s, CrackLaw{}), t2 = tip_state(g, w.material, s, mixed);
  EXPECT_DOUBLE_EQ(t1.K_eff, t1.K_I);
  EXPECT_NEAR(t2.K_eff, std::sqrt(t2.K_I * t2.K_I + 0.5 * t2.K_II * t2.K_II), 1e-12 * t2.K_eff);
  EXPECT_NEAR(t2.K_II, w.material.G_Pa() * 2e-9 / strip_length(g, g.c) * std::sqrt(M_PI * g.c), 1e-12 * t2.K_II);
}

TEST(CrackGrowth, EnergyReleaseLawOnsetMatchesMinusDUdA) {
  // G = -dU/dA at fixed stretch (A = 2c), checked against a finite difference of the
  // strip-model stiffness; onset where E_b G = K_Ic^2.
  World w = two_disks(1e-4);
  const BondMaterial& m = w.material;
  BondGeometry g = bond_geometry(w, 0);
  const double u = 1e-9, h = 1e-9;
  BondGeometry gp = g, gm = g;
  gp.c += h;
  gm.c -= h;
  const double dU_dc = 0.5 * u * u * (bond_stiffness(gp, m.E_Pa, m.nu).kn - bond_stiffness(gm, m.E_Pa, m.nu).kn) / (2 * h);
  const double G_fd = -0.5 * dU_dc;
  CrackLaw law;
  law.kind = CrackLawKind::EnergyRelease;
  const TipState t = tip_state(g, m, BondStrain{u, 0, 0}, law);
  EXPECT_NEAR(t.K_eff * t.K_eff / m.E_Pa, G_fd, 1e-5 * G_fd);
}
