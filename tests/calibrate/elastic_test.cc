#include "calibrate/elastic.h"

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

// Eqs. 2-3 against the paper's Table 1 (the paper's 2L/T convention on both sides), to the
// paper's three digits: half a unit of the last digit.
TEST(ElasticEquations, ReproduceTable1) {
  struct Row { double c_l, c_s, nu, E_over_rho; };
  const Row table1[] = {{1480, 830, 0.271, 1.75e6}, {1050, 610, 0.245, 0.93e6},
                        {1430, 830, 0.246, 1.72e6}, {1160, 650, 0.271, 1.07e6},
                        {1490, 850, 0.259, 1.82e6}, {1440, 810, 0.269, 1.66e6}};
  for (const Row& r : table1) {
    const auto k = isotropic_from_speeds({r.c_l, r.c_s});
    ASSERT_TRUE(k);
    EXPECT_NEAR(k->nu, r.nu, 5e-4) << r.c_l << " " << r.c_s;
    EXPECT_NEAR(k->E_over_rho_m2_s2, r.E_over_rho, 5e3) << r.c_l << " " << r.c_s;
  }
}

TEST(ElasticEquations, InverseAndAdmissibleRange) {
  for (double nu : {-0.9, -0.3, 0.0, 0.271, 0.49}) {
    const WaveSpeeds c = speeds_from_isotropic({nu, 1.75e6});
    const auto k = isotropic_from_speeds(c);
    ASSERT_TRUE(k);
    EXPECT_NEAR(k->nu, nu, 1e-12);
    EXPECT_LT(rel(k->E_over_rho_m2_s2, 1.75e6), 1e-12);
  }
  EXPECT_FALSE(isotropic_from_speeds({1000.0, 0.0}));
  EXPECT_FALSE(isotropic_from_speeds({1000.0, 1000.0 * std::sqrt(3.0) / 2.0 + 1e-9}));
}

std::vector<WaveMeasurement> exact_rows(double E, double nu, double rho, int n) {
  const WaveSpeeds c = speeds_from_isotropic({nu, E / rho});
  return std::vector<WaveMeasurement>(n, {c.c_l_m_s, c.c_s_m_s, rho});
}

// Noise-free synthetic speeds recover (E, nu, rho) to 1e-8 relative, from a generic start.
TEST(ElasticFit, RecoversExactConstants) {
  for (double nu : {-0.5, 0.0, 0.271, 0.45}) {
    for (int n : {1, 4}) {
      const ElasticFit f = fit_elastic(exact_rows(2.92e9, nu, 1670.0, n));
      ASSERT_TRUE(f.nu && f.E_Pa && f.E_over_rho_m2_s2) << nu;
      EXPECT_NEAR(f.nu->value, nu, 1e-8);
      EXPECT_LT(rel(f.E_Pa->value, 2.92e9), 1e-8);
      EXPECT_LT(rel(f.rho_bulk_kg_m3.value, 1670.0), 1e-12);
      EXPECT_TRUE(f.summary.converged);
      // No scatter: the stated default uncertainty, said in the diagnostics.
      EXPECT_EQ(f.weights, "default_relative");
      EXPECT_FALSE(f.summary.diagnostics.empty());
      ASSERT_TRUE(f.nu->sigma);
      EXPECT_GT(*f.nu->sigma, 0.0);
    }
  }
}

// One row with the default 1 % speed uncertainty: the propagated sigma of nu is first-order
// error propagation through Eq. 2 with sigma(c_l) = 1 % c_l, sigma(c_s) = 1 % c_s.
TEST(ElasticFit, SingleRowSigmaIsTheDefaultUncertaintyPropagated) {
  const double cl = 2960.0, cs = 1660.0;
  const ElasticFit f = fit_elastic({{cl, cs, 1670.0}});
  ASSERT_TRUE(f.nu && f.nu->sigma);
  const double h = 1e-3;
  auto nu_of = [](double l, double s) { return isotropic_from_speeds({l, s})->nu; };
  const double dl = (nu_of(cl + h, cs) - nu_of(cl - h, cs)) / (2 * h);
  const double ds = (nu_of(cl, cs + h) - nu_of(cl, cs - h)) / (2 * h);
  const double expected = std::hypot(dl * 0.01 * cl, ds * 0.01 * cs);
  EXPECT_LT(rel(*f.nu->sigma, expected), 1e-5);
}

// The estimate is Eqs. 2-3 applied to the mean speeds (the model reaches any admissible pair).
TEST(ElasticFit, EqualsEquationsOfTheMeanSpeeds) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.03);
  std::vector<WaveMeasurement> rows;
  double sl = 0, ss = 0;
  for (int i = 0; i < 6; ++i) {
    rows.push_back({2960.0 * (1 + g(rng)), 1660.0 * (1 + g(rng)), 1670.0 * (1 + 0.1 * g(rng))});
    sl += rows.back().c_l_m_s;
    ss += rows.back().c_s_m_s;
  }
  const ElasticFit f = fit_elastic(rows);
  const auto k = isotropic_from_speeds({sl / 6, ss / 6});
  ASSERT_TRUE(f.nu && k);
  EXPECT_NEAR(f.nu->value, k->nu, 1e-9);
  EXPECT_LT(rel(f.E_over_rho_m2_s2->value, k->E_over_rho_m2_s2), 1e-9);
  EXPECT_EQ(f.weights, "sample_covariance");
  EXPECT_NEAR(f.summary.reduced_chi2.value(), 1.0, 1e-6);  // weights from the data's own spread
}

// The reported sigma matches the scatter of repeated fits: 200 seeded noise draws of 8 rows;
// the empirical std of fitted nu (and E/rho) within 20 % of the mean reported sigma. Once with
// independent speed errors, once with a shared packing factor that correlates c_l and c_s.
void monte_carlo(double correlated, double independent, std::uint64_t seed) {
  const double nu0 = 0.271, Er0 = 1.75e6;
  const WaveSpeeds c0 = speeds_from_isotropic({nu0, Er0});
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const int draws = 200, n = 8;
  std::vector<double> nus, ers;
  double sum_sigma_nu = 0.0, sum_sigma_er = 0.0;
  for (int d = 0; d < draws; ++d) {
    std::vector<WaveMeasurement> rows;
    for (int i = 0; i < n; ++i) {
      const double common = 1.0 + correlated * g(rng);
      rows.push_back({c0.c_l_m_s * common * (1.0 + independent * g(rng)),
                      c0.c_s_m_s * common * (1.0 + independent * g(rng)), 1670.0});
    }
    const ElasticFit f = fit_elastic(rows);
    ASSERT_TRUE(f.nu && f.nu->sigma && f.E_over_rho_m2_s2 && f.E_over_rho_m2_s2->sigma);
    nus.push_back(f.nu->value);
    ers.push_back(f.E_over_rho_m2_s2->value);
    sum_sigma_nu += *f.nu->sigma;
    sum_sigma_er += *f.E_over_rho_m2_s2->sigma;
  }
  auto stdev = [](const std::vector<double>& x) {
    double m = 0, s = 0;
    for (double v : x) m += v;
    m /= x.size();
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / (x.size() - 1));
  };
  EXPECT_LT(rel(stdev(nus), sum_sigma_nu / draws), 0.2)
      << "empirical " << stdev(nus) << " reported " << sum_sigma_nu / draws;
  EXPECT_LT(rel(stdev(ers), sum_sigma_er / draws), 0.2)
      << "empirical " << stdev(ers) << " reported " << sum_sigma_er / draws;
}

TEST(ElasticFit, SigmaMatchesMonteCarloScatterIndependentErrors) { monte_carlo(0.0, 0.02, 11); }
TEST(ElasticFit, SigmaMatchesMonteCarloScatterCorrelatedErrors) { monte_carlo(0.03, 0.01, 12); }

TEST(ElasticFit, DensitySpreadEntersTheErrorOfE) {
  std::vector<WaveMeasurement> rows = {{2960, 1660, 1600}, {2961, 1661, 1700},
                                       {2959, 1659, 1650}, {2960, 1660.5, 1720}};
  const ElasticFit f = fit_elastic(rows);
  ASSERT_TRUE(f.E_Pa && f.E_Pa->sigma && f.E_over_rho_m2_s2->sigma && f.rho_bulk_kg_m3.sigma);
  const double a = f.rho_bulk_kg_m3.value * *f.E_over_rho_m2_s2->sigma;
  const double b = f.E_over_rho_m2_s2->value * *f.rho_bulk_kg_m3.sigma;
  EXPECT_LT(rel(*f.E_Pa->sigma, std::hypot(a, b)), 1e-12);
  EXPECT_GT(b, a);  // here the density dominates
}

// Data that determine nothing give diagnostics and absent fields, never a crash or a number.
TEST(ElasticFit, UndeterminedInputsAreDiagnostics) {
  const ElasticFit zero_shear = fit_elastic({{1500, 0, 1670}, {1490, 0, 1670}});
  EXPECT_FALSE(zero_shear.nu);
  EXPECT_FALSE(zero_shear.E_Pa);
  EXPECT_FALSE(zero_shear.E_over_rho_m2_s2);
  EXPECT_FALSE(zero_shear.summary.diagnostics.empty());
  EXPECT_DOUBLE_EQ(zero_shear.rho_bulk_kg_m3.value, 1670.0);

  const ElasticFit too_slow = fit_elastic({{1000, 900, 1670}});
  EXPECT_FALSE(too_slow.nu);
  EXPECT_FALSE(too_slow.summary.diagnostics.empty());

  const ElasticFit none = fit_elastic({});
  EXPECT_FALSE(none.nu);
  EXPECT_FALSE(none.summary.diagnostics.empty());
}

TEST(ElasticCsv, ReadsRowsAndSeeds) {
  TempFile f("# two seeds\nseed,c_l_m_s,c_s_m_s,rho_bulk_kg_m3\n1,2960,1660,1670\n2,2950,1650,1668\n");
  const ElasticData d = read_elastic_csv(f.path());
  ASSERT_EQ(d.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(d.rows[1].c_s_m_s, 1650);
  EXPECT_EQ(d.seeds, (std::vector<long long>{1, 2}));
}

TEST(ElasticCsv, MalformedInputNamesTheLine) {
  TempFile missing("c_l_m_s,rho_bulk_kg_m3\n2960,1670\n");
  std::string m = input_error_of([&] { read_elastic_csv(missing.path()); });
  EXPECT_NE(m.find(":1:"), std::string::npos) << m;
  EXPECT_NE(m.find("c_s_m_s"), std::string::npos) << m;

  TempFile word("c_l_m_s,c_s_m_s,rho_bulk_kg_m3\n2960,1660,1670\n2960,fast,1670\n");
  m = input_error_of([&] { read_elastic_csv(word.path()); });
  EXPECT_NE(m.find(":3:"), std::string::npos) << m;
  EXPECT_NE(m.find("'fast'"), std::string::npos) << m;

  TempFile seed("seed,c_l_m_s,c_s_m_s,rho_bulk_kg_m3\n1.5,2960,1660,1670\n");
  m = input_error_of([&] { read_elastic_csv(seed.path()); });
  EXPECT_NE(m.find("'seed'"), std::string::npos) << m;

  TempFile negative("c_l_m_s,c_s_m_s,rho_bulk_kg_m3\n2960,-1660,1670\n");
  m = input_error_of([&] { read_elastic_csv(negative.path()); });
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;
  EXPECT_NE(m.find("c_s_m_s"), std::string::npos) << m;
}

TEST(ElasticCsv, ShippedExampleFits) {
  const ElasticData d = read_elastic_csv(std::string(GRANLAB_CALIBRATE_DATA_DIR) + "/elastic_waves.csv");
  const ElasticFit f = fit_elastic(d.rows);
  ASSERT_TRUE(f.nu && f.nu->sigma && f.E_Pa && f.E_Pa->sigma);
  EXPECT_GT(f.nu->value, 0.2);
  EXPECT_LT(f.nu->value, 0.33);
}

}  // namespace
}  // namespace granlab::calibrate
