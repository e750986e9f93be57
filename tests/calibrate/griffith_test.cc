#include "calibrate/griffith.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "temp_file.h"

namespace granlab::calibrate {
namespace {

using testing::input_error_of;
using testing::TempFile;

constexpr double kPi = 3.14159265358979323846;
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Half-lengths log-spaced over [a_lo, a_hi], strengths from Griffith's law.
std::vector<CrackStrength> griffith_data(double K, double a0, double a_lo, double a_hi, int n,
                                         std::optional<double> W = std::nullopt) {
  std::vector<CrackStrength> rows;
  for (int i = 0; i < n; ++i) {
    const double a = a_lo * std::pow(a_hi / a_lo, i / (n - 1.0));
    rows.push_back({a, griffith_strength(K, a0, a, W), W});
  }
  return rows;
}

// Noise-free data from (K_Ic, a0) give them back to 1e-8 relative.
TEST(GriffithFit, RecoversToughnessAndFlawSize) {
  const double K = 1.0e6, a0 = 2.0e-4;
  const GriffithFit f = fit_griffith(griffith_data(K, a0, 1e-4, 1e-2, 12));
  ASSERT_TRUE(f.griffith.K_Ic_Pa_sqrt_m && f.griffith.a0_m);
  EXPECT_LT(rel(f.griffith.K_Ic_Pa_sqrt_m->value, K), 1e-8);
  EXPECT_LT(rel(f.griffith.a0_m->value, a0), 1e-8);
  EXPECT_TRUE(f.griffith.summary.converged);
  // a power law with a0 sees m = 1/2 and the same a0.
  ASSERT_TRUE(f.power_a0.m && f.power_a0.a0_m);
  EXPECT_NEAR(f.power_a0.m->value, 0.5, 1e-6);
  EXPECT_LT(rel(f.power_a0.a0_m->value, a0), 1e-6);
}

// Noise-free data from the point-stress law give (C, r) back to 1e-8 relative; its free
// exponent over a <= 6 r is clearly below Griffith's 1/2 (the law behind the DEM's m = 0.4).
TEST(GriffithFit, RecoversPointStressLaw) {
  const double C = 8.0e7, r = 1.4e-3;
  std::vector<CrackStrength> rows;
  for (int n = 1; n <= 25; n += 3) rows.push_back({1.05e-3 * n, point_stress_strength(C, r, 1.05e-3 * n), std::nullopt});
  const GriffithFit f = fit_griffith(rows);
  ASSERT_TRUE(f.point_stress.C_Pa && f.point_stress.r_m);
  EXPECT_LT(rel(f.point_stress.C_Pa->value, C), 1e-8);
  EXPECT_LT(rel(f.point_stress.r_m->value, r), 1e-8);
  ASSERT_TRUE(f.power.m);
  EXPECT_LT(f.power.m->value, 0.45);
  // Far from the tip scale it is Griffith's law with K = C sqrt(2 pi r) (a >> r).
  const double a = 1e4 * r;
  EXPECT_LT(rel(point_stress_strength(C, r, a), griffith_strength(C * std::sqrt(2 * kPi * r), 0.0, a)), 1e-4);
}

// The free exponent on pure Griffith data is 1/2 to 1e-6, and A = K_Ic / sqrt(pi).
TEST(GriffithFit, FreeExponentOfPureGriffithIsOneHalf) {
  const double K = 3.0e5;
  const GriffithFit f = fit_griffith(griffith_data(K, 0.0, 1e-4, 3e-2, 10));
  ASSERT_TRUE(f.power.m && f.power.A);
  EXPECT_NEAR(f.power.m->value, 0.5, 1e-6);
  EXPECT_LT(rel(f.power.A->value, K / std::sqrt(kPi)), 1e-6);
  ASSERT_TRUE(f.griffith_pure.K_Ic_Pa_sqrt_m);
  EXPECT_LT(rel(f.griffith_pure.K_Ic_Pa_sqrt_m->value, K), 1e-9);
  // The regime starts at the shortest crack: the pure law is exact.
  ASSERT_TRUE(f.regime);
  EXPECT_DOUBLE_EQ(f.regime->min_half_length_m, 1e-4);
  EXPECT_LT(f.regime->max_relative_error, 1e-9);
}

// Data generated in a strip of width W, with the Feddersen factor, are recovered when W is
// given, and fitted wrongly when it is not.
TEST(GriffithFit, RecoversFiniteWidthCorrection) {
  const double K = 1.0e6, a0 = 5e-4, W = 0.059;
  const auto rows = griffith_data(K, a0, 1e-3, 0.4 * W, 12, W);
  const GriffithFit f = fit_griffith(rows);
  EXPECT_TRUE(f.finite_width);
  ASSERT_TRUE(f.griffith.K_Ic_Pa_sqrt_m && f.griffith.a0_m);
  EXPECT_LT(rel(f.griffith.K_Ic_Pa_sqrt_m->value, K), 1e-8);
  EXPECT_LT(rel(f.griffith.a0_m->value, a0), 1e-8);
  ASSERT_TRUE(f.power_a0.m);
  EXPECT_NEAR(f.power_a0.m->value, 0.5, 1e-6);

  std::vector<CrackStrength> no_width = rows;
  for (auto& r : no_width) r.width_m.reset();
  const GriffithFit g = fit_griffith(no_width);
  ASSERT_TRUE(g.power.m);
  EXPECT_GT(std::abs(g.power.m->value - 0.5), 0.05);  // the strip's weakening looks like m > 1/2
}

TEST(GriffithFit, FeddersenFactor) {
  EXPECT_DOUBLE_EQ(feddersen_factor(0.1, std::nullopt), 1.0);
  EXPECT_NEAR(feddersen_factor(0.0, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(feddersen_factor(0.25, 1.0), std::sqrt(std::sqrt(2.0)), 1e-14);  // sec(pi/4) = sqrt 2
}

// Intact samples (a = 0) enter the fits with a0: their strength is K / sqrt(pi a0).
TEST(GriffithFit, IntactRowsEnterTheA0Fits) {
  const double K = 1.0e6, a0 = 3e-4;
  auto rows = griffith_data(K, a0, 1e-4, 1e-2, 8);
  rows.push_back({0.0, K / std::sqrt(kPi * a0), std::nullopt});
  const GriffithFit f = fit_griffith(rows);
  ASSERT_TRUE(f.griffith.a0_m);
  EXPECT_LT(rel(f.griffith.a0_m->value, a0), 1e-8);
  EXPECT_EQ(f.griffith.n_points, 9);
  EXPECT_EQ(f.griffith_pure.n_points, 8);
}

// Standard errors scaled by the residual variance match the scatter of repeated fits
// (200 draws of 12 points with 5 % log-normal scatter): within 20 %.
TEST(GriffithFit, SigmaMatchesMonteCarloScatter) {
  const double K = 1.0e6, a0 = 2e-4;
  const auto clean = griffith_data(K, a0, 5e-5, 2e-2, 12);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.05);
  std::vector<double> logK;
  double sum_rel_sigma = 0.0;
  const int draws = 200;
  for (int d = 0; d < draws; ++d) {
    auto rows = clean;
    for (auto& r : rows) r.strength_Pa *= std::exp(g(rng));
    const GriffithFit f = fit_griffith(rows);
    ASSERT_TRUE(f.griffith.K_Ic_Pa_sqrt_m && f.griffith.K_Ic_Pa_sqrt_m->sigma);
    logK.push_back(std::log(f.griffith.K_Ic_Pa_sqrt_m->value));
    sum_rel_sigma += *f.griffith.K_Ic_Pa_sqrt_m->sigma / f.griffith.K_Ic_Pa_sqrt_m->value;
  }
  double m = 0, s = 0;
  for (double v : logK) m += v;
  m /= draws;
  for (double v : logK) s += (v - m) * (v - m);
  const double empirical = std::sqrt(s / (draws - 1));
  EXPECT_LT(rel(empirical, sum_rel_sigma / draws), 0.2)
      << "empirical " << empirical << " reported " << sum_rel_sigma / draws;
}

// One gross outlier: Huber and Cauchy (scale 5 % in log strength) keep K_Ic within 2 %, plain
// least squares does not.
TEST(GriffithFit, RobustLossResistsAnOutlier) {
  const double K = 1.0e6;
  auto rows = griffith_data(K, 1e-4, 1e-4, 1e-2, 12);
  rows[5].strength_Pa *= 3.0;
  GriffithOptions o;
  const GriffithFit plain = fit_griffith(rows, o);
  o.loss = RobustLoss::kHuber;
  const GriffithFit huber = fit_griffith(rows, o);
  o.loss = RobustLoss::kCauchy;
  const GriffithFit cauchy = fit_griffith(rows, o);
  ASSERT_TRUE(plain.griffith.K_Ic_Pa_sqrt_m && huber.griffith.K_Ic_Pa_sqrt_m &&
              cauchy.griffith.K_Ic_Pa_sqrt_m);
  EXPECT_GT(rel(plain.griffith.K_Ic_Pa_sqrt_m->value, K), 0.03);
  EXPECT_LT(rel(huber.griffith.K_Ic_Pa_sqrt_m->value, K), 0.02);
  EXPECT_LT(rel(cauchy.griffith.K_Ic_Pa_sqrt_m->value, K), 0.01);
}

// With a0 > 0 the pure law holds to 5 % only for cracks long against a0: sqrt(a / (a + a0))
// is 5 % low at a ~ 10 a0, less after the refit of K_Ic spreads the misfit.
TEST(GriffithFit, RegimeStartsWhereA0StopsMattering) {
  const double K = 1.0e6, a0 = 1e-3;
  const GriffithFit f = fit_griffith(griffith_data(K, a0, 1e-4, 0.3, 30));
  ASSERT_TRUE(f.regime);
  EXPECT_GT(f.regime->min_half_length_m, 2 * a0);
  EXPECT_LT(f.regime->min_half_length_m, 20 * a0);
  EXPECT_LE(f.regime->max_relative_error, 0.05);
  EXPECT_GE(f.regime->n_points, 3);
  // Every point of the tail is within 5 % of the refitted pure law.
  for (const auto& r : griffith_data(K, a0, 1e-4, 0.3, 30))
    if (r.half_length_m >= f.regime->min_half_length_m) {
      EXPECT_LE(std::abs(griffith_strength(f.regime->K_Ic_Pa_sqrt_m, 0, r.half_length_m) /
                             r.strength_Pa - 1),
                0.05 + 1e-12);
    }
}

// Data that cannot determine two parameters give diagnostics and absent fields.
TEST(GriffithFit, RankDeficiencyIsADiagnostic) {
  const GriffithFit one = fit_griffith({{1e-3, 1e7, std::nullopt}});
  EXPECT_FALSE(one.griffith.K_Ic_Pa_sqrt_m);
  EXPECT_FALSE(one.griffith.a0_m);
  EXPECT_FALSE(one.griffith.summary.diagnostics.empty());
  EXPECT_FALSE(one.power.m);
  // the one-parameter pure law is determined, but has no error estimate
  ASSERT_TRUE(one.griffith_pure.K_Ic_Pa_sqrt_m);
  EXPECT_FALSE(one.griffith_pure.K_Ic_Pa_sqrt_m->sigma);
  EXPECT_FALSE(one.regime);

  // Several samples at one crack length: only K / sqrt(a + a0) is determined.
  const GriffithFit same = fit_griffith({{1e-3, 1e7, std::nullopt}, {1e-3, 1.1e7, std::nullopt},
                                         {1e-3, 0.9e7, std::nullopt}});
  EXPECT_FALSE(same.griffith.K_Ic_Pa_sqrt_m);
  EXPECT_FALSE(same.griffith.a0_m);
  EXPECT_FALSE(same.griffith.summary.diagnostics.empty());
  EXPECT_FALSE(same.power.m);

  const GriffithFit none = fit_griffith({});
  EXPECT_FALSE(none.griffith.K_Ic_Pa_sqrt_m);
}

TEST(GriffithCsv, ReadsWidthFromColumnOrOption) {
  TempFile f("half_length_m,strength_Pa,width_m\n0.001,1e7,0.059\n0.002,8e6,0.059\n");
  const GriffithData d = read_griffith_csv(f.path());
  ASSERT_EQ(d.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(d.rows[0].width_m.value(), 0.059);
  std::string m = input_error_of([&] { read_griffith_csv(f.path(), 0.059); });
  EXPECT_NE(m.find("width"), std::string::npos) << m;

  TempFile g("half_length_m,strength_Pa\n0.001,1e7\n");
  EXPECT_DOUBLE_EQ(read_griffith_csv(g.path(), 0.05).rows[0].width_m.value(), 0.05);
  EXPECT_FALSE(read_griffith_csv(g.path()).rows[0].width_m);
}

TEST(GriffithCsv, MalformedInputNamesTheLine) {
  TempFile negative("half_length_m,strength_Pa\n0.001,1e7\n0.002,-5e6\n");
  std::string m = input_error_of([&] { read_griffith_csv(negative.path()); });
  EXPECT_NE(m.find(":3:"), std::string::npos) << m;
  EXPECT_NE(m.find("strength_Pa"), std::string::npos) << m;
  EXPECT_NE(m.find("-5e6"), std::string::npos) << m;

  TempFile missing("half_length_m,width_m\n0.001,0.05\n");
  m = input_error_of([&] { read_griffith_csv(missing.path()); });
  EXPECT_NE(m.find(":1:"), std::string::npos) << m;
  EXPECT_NE(m.find("strength_Pa"), std::string::npos) << m;

  TempFile text("half_length_m,strength_Pa\n1 mm,1e7\n");
  m = input_error_of([&] { read_griffith_csv(text.path()); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;

  TempFile wide("half_length_m,strength_Pa,width_m\n0.03,1e7,0.059\n");
  m = input_error_of([&] { read_griffith_csv(wide.path()); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;
  EXPECT_NE(m.find("2 a < W"), std::string::npos) << m;
}

TEST(GriffithCsv, ShippedExampleFits) {
  const GriffithData d =
      read_griffith_csv(std::string(GRANLAB_CALIBRATE_DATA_DIR) + "/griffith_flat.csv");
  const GriffithFit f = fit_griffith(d.rows);
  ASSERT_TRUE(f.griffith.K_Ic_Pa_sqrt_m && f.griffith.K_Ic_Pa_sqrt_m->sigma);
  EXPECT_TRUE(f.finite_width);
}

}  // namespace
}  // namespace granlab::calibrate
