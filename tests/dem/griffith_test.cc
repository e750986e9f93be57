// The Griffith laboratory: the paper's sample, its cracks, the static event-driven path
// against the explicit dynamic path, the energy ledger, and Griffith's law on a large sample.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/labs/griffith.h"
#include "dem/stable_step.h"

using namespace granlab::dem;

namespace {

// The top-row speed that brings the sample to `load_m` after `steps` steps.
double pull_for(const GriffithSpec& s, double load_m, double steps, double dt_fraction) {
  World w = build_tensile_sample(s);
  const StableStep st = stable_step(w.p, w.bonds);
  return load_m / (steps * dt_fraction * st.dt_stable_s);
}

}  // namespace

TEST(Griffith, PaperSampleHas472ParticlesAnd877Bonds) {
  const GriffithSpec s = paper_spec();
  const World w = build_tensile_sample(s);
  EXPECT_EQ(w.p.size(), 472u);
  EXPECT_EQ(w.bonds.size(), 877u);
  EXPECT_EQ(w.groups[0].members.size(), 59u);
  EXPECT_EQ(w.groups[1].members.size(), 59u);
}

TEST(Griffith, CrackSetsHaveTheDocumentedGeometry) {
  const GriffithSpec s = paper_spec();
  const World w = build_tensile_sample(s);
  // Flat, N = 7: vertical bonds between rows 3 and 4, columns 26..32.
  const auto flat = crack_bonds(w, s, CrackSet::Flat, 7);
  ASSERT_EQ(flat.size(), 7u);
  for (std::size_t q = 0; q < 7; ++q) {
    EXPECT_EQ(w.bonds.i[flat[q]], 3 * 59 + 26 + int(q));
    EXPECT_EQ(w.bonds.j[flat[q]], 4 * 59 + 26 + int(q));
  }
  // Irregular, N = 7: segments of 3, 3, 1 on planes 3|4, 4|5, 3|4.
  const auto irr = crack_bonds(w, s, CrackSet::Irregular, 7);
  ASSERT_EQ(irr.size(), 7u);
  EXPECT_EQ(w.bonds.i[irr[3]], 4 * 59 + 29);
  EXPECT_EQ(w.bonds.j[irr[3]], 5 * 59 + 29);
  EXPECT_EQ(w.bonds.i[irr[6]], 3 * 59 + 32);
  // Connected: plus the two horizontal bonds in row 4 joining the segment ends.
  const auto con = crack_bonds(w, s, CrackSet::Connected, 7);
  ASSERT_EQ(con.size(), 9u);
  EXPECT_EQ(w.bonds.i[con[3]], 4 * 59 + 28);
  EXPECT_EQ(w.bonds.j[con[3]], 4 * 59 + 29);
}

TEST(Griffith, IntactSampleStrengthIsTheSingleBondOnset) {
  // Uniform tension: every vertical bond carries sigma s; the strength is where one
  // reaches K_I = K_Ic, i.e. at the bond stretch u* = K_Ic L(c0) / (E sqrt(pi c0)), with
  // the 7 bond rows in series: sigma = K_n u* / s.
  const GriffithSpec s = paper_spec();
  const StrengthResult r = static_strength(s, CrackSet::Flat, 0, CrackLaw{});
  const World w = build_tensile_sample(s);
  const BondGeometry g = bond_geometry(w, 0);
  const double u = w.material.K_Ic_Pa_sqrt_m * strip_length(g, g.c) / (w.material.E_Pa * std::sqrt(M_PI * g.c));
  EXPECT_NEAR(r.strength_Pa, w.bonds.kn[0] * u / spacing_m(s), 1e-6 * r.strength_Pa);
  EXPECT_NEAR(r.load_m, 7 * u, 1e-6 * r.load_m);
}

TEST(Griffith, StaticAndDynamicStrengthAgree) {
  const GriffithSpec s = paper_spec();
  const CrackLaw law;
  const StrengthResult st = static_strength(s, CrackSet::Flat, 5, law);
  ASSERT_GT(st.strength_Pa, 0);
  DynamicOptions o;
  o.damping = 0.7;
  o.pull_m_s = pull_for(s, st.load_m, 20000, o.dt_fraction);
  o.duration_s = 1.5 * st.load_m / o.pull_m_s;
  const DynamicResult dy = dynamic_strength(s, CrackSet::Flat, 5, law, o);
  ASSERT_GT(dy.strength_Pa, 0);
  EXPECT_NEAR(dy.strength_Pa, st.strength_Pa, 0.01 * st.strength_Pa);
  // Same first bond (or its mirror image across the centre line).
  ASSERT_FALSE(dy.log.breaks.empty());
  EXPECT_NEAR(std::abs(dy.log.breaks[0].x_m - 0.5 * (59 - 1) * spacing_m(s) - 1e-3),
              std::abs(st.first_x_m - 0.5 * (59 - 1) * spacing_m(s) - 1e-3), 1e-6);
  std::printf("static %.6g Pa, dynamic %.6g Pa (rel %.2e), %zu steps\n", st.strength_Pa, dy.strength_Pa,
              dy.strength_Pa / st.strength_Pa - 1, dy.run.steps_done);
}

TEST(Griffith, EnergyLedgerBalancesThroughBreaks) {
  // Work of the loading = stored + kinetic + damping + released, through crack growth and
  // the breaks that follow the first one.
  const GriffithSpec s = paper_spec();
  const CrackLaw law;
  const StrengthResult st = static_strength(s, CrackSet::Flat, 5, law);
  DynamicOptions o;
  o.damping = 0.7;
  o.pull_m_s = pull_for(s, st.load_m, 10000, o.dt_fraction);
  o.duration_s = 1.3 * st.load_m / o.pull_m_s;
  o.stop_on_break = false;
  const DynamicResult dy = dynamic_strength(s, CrackSet::Flat, 5, law, o);
  ASSERT_GT(dy.log.breaks.size(), 1u);
  const Ledger& L = dy.run.ledger;
  const std::size_t k = L.kinetic.size() - 1;
  ASSERT_GT(L.released[k], 0);
  EXPECT_LT(std::abs(L.balance_error(k)), 1e-3 * L.drive_work[k]);  // measured 8e-8
  std::printf("work %.6g J/m, stored %.6g, damping %.6g, released %.6g, error %.2e (relative), %zu breaks\n",
              L.drive_work[k], L.bond[k] + L.kinetic[k], L.damping[k], L.released[k],
              L.balance_error(k) / L.drive_work[k], dy.log.breaks.size());
}

TEST(Griffith, FlatCrackSlopeSteepensTowardGriffithAsTheGripsRecede) {
  // Griffith is sigma_c ~ a^-1/2. Between grips the long cracks are shielded and the curve
  // flattens. The model does not reach m = 0.5 +- 0.05 on the sizes a test can afford (the
  // 100 x 201 sample gives m = 0.40; 150 x 301 gives a plain slope of -0.43 over N >= 6),
  // so this test checks what must hold whatever the size: strength falls with crack length,
  // and the log-log slope over N >= 6 steepens from the 8-row paper array to the large
  // sample, without passing Griffith's -1/2.
  auto slope_of = [](const GriffithSpec& s) {
    std::vector<double> a, sigma;
    for (int n : {6, 9, 13, 18, 25}) {
      a.push_back(half_length_m(s, n));
      sigma.push_back(static_strength(s, CrackSet::Flat, n, CrackLaw{}).strength_Pa);
    }
    for (std::size_t k = 1; k < sigma.size(); ++k) EXPECT_LT(sigma[k], sigma[k - 1]);
    return loglog_fit(a, sigma, a.front()).slope;
  };
  const double paper = slope_of(paper_spec()), large = slope_of(large_spec(1));
  // Why not -1/2: the first break is decided by the stress on the tip bond, a finite
  // distance r ahead of the tip, and the centre crack's exact field there is
  // sigma_yy = sigma (a + r) / sqrt(2 a r + r^2) (Westergaard), so
  //     sigma_c = C sqrt(2 a r + r^2) / (a + r),
  // whose log-log slope tends to -1/2 only for a >> r (it is -0.40 over N = 6..25 for
  // r = s). One constant C and r fitted to the large sample must describe its strengths
  // within 2 %, with r of the order of the spacing.
  {
    const GriffithSpec s = large_spec(1);
    std::vector<double> a, sigma;
    for (int n : {4, 6, 9, 13, 18, 25}) {
      a.push_back(half_length_m(s, n));
      sigma.push_back(static_strength(s, CrackSet::Flat, n, CrackLaw{}).strength_Pa);
    }
    const double sp = spacing_m(s);
    double best_rms = HUGE_VAL, best_r = 0;
    for (double r = 0.05 * sp; r <= 4.0 * sp; r += 0.01 * sp) {
      double mean = 0;
      std::vector<double> res(a.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        res[k] = std::log(sigma[k]) - std::log(std::sqrt(2 * a[k] * r + r * r) / (a[k] + r));
        mean += res[k] / double(a.size());
      }
      double rms = 0;
      for (double x : res) rms += (x - mean) * (x - mean) / double(a.size());
      if (std::sqrt(rms) < best_rms) best_rms = std::sqrt(rms), best_r = r;
    }
    std::printf("tip-stress model: r = %.3f spacings, rms misfit %.2f %%\n", best_r / sp, 100 * best_rms);
    EXPECT_LT(best_rms, 0.02);
    EXPECT_GT(best_r, 0.2 * sp);
    EXPECT_LT(best_r, 3.0 * sp);
  }
  std::printf("log-log slope over N >= 6: paper 8 x 59 %.4f, large 100 x 201 %.4f\n", paper, large);
  EXPECT_LT(large, paper - 0.05);  // clearly steeper once the grips are far
  EXPECT_GT(large, -0.55);         // never steeper than Griffith (with its 0.05 margin)
}

namespace granlab::dem {
namespace {

TEST(Griffith, FailureRunsUnstablyFromTheFirstBreak) {
  // Loaded past the first break to failure (static path), the 8 x 59 array never carries
  // more than at its first break: under fixed grips each break raises the load on the next
  // tip bond, so the peak stress is the strength (to 1e-9), and the run ends with a crack
  // through the width (at least the 59 bonds crossing one plane broken).
  StaticOptions opt;
  opt.stop_at_first_break = false;
  opt.max_events = 20000;
  for (int n : {0, 6, 25}) {
    World w;
    const StrengthResult r = static_strength(paper_spec(), CrackSet::Flat, n, CrackLaw{}, opt, &w);
    EXPECT_GT(r.strength_Pa, 0.0) << n;
    EXPECT_NEAR(r.peak_Pa / r.strength_Pa, 1.0, 1e-9) << n;
    EXPECT_LE(w.bonds.count_intact(), w.bonds.size() - 59) << n;
  }
}

}  // namespace
}  // namespace granlab::dem
