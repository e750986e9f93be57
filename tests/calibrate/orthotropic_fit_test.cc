// The orthotropic law through the continuum (calibrate/orthotropic_fit.h): from readings that
// the continuum itself made with a known orthotropic law, along and across, the fit recovers
// C11, C22, C12 and C66.
#include "calibrate/orthotropic_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace granlab::calibrate {
namespace {

const std::string kWaveScene = std::string(GRANLAB_STUDY_DATA_DIR) + "/continuum/wave_p.toml";

// Three rows spread by about 1 % around the readings, whose mean is the readings exactly.
std::vector<WaveMeasurement> rows_around(double c_l, double c_s, double rho) {
  const double d[3][2] = {{0.01, 0.0}, {-0.01, 0.01}, {0.0, -0.01}};
  std::vector<WaveMeasurement> rows;
  for (const auto& e : d) rows.push_back({c_l * (1 + e[0]), c_s * (1 + e[1]), rho});
  return rows;
}

struct Synthetic {
  ContinuumOrthotropicFit fit;
  std::array<double, 4> truth;
};

// Readings the continuum makes with `truth` on the paper's block (42 x 32 mm) and the same
// turned (32 x 42), 1 mm cells, spectrum; the fit from an isotropic start (nu = 0.25, so a
// coupling C12 / sqrt(C11 C22) of 1/3) 10 % off the along P modulus.
Synthetic fit_synthetic(const std::array<double, 4>& truth, bool free_c12) {
  const ContinuumWaveSetup along =
      wave_setup(kWaveScene, {0.042, 0.032, 1e-3, 2e-6, 250e-6}, FrontSign::kDrive, WaveReading::kSpectrum);
  const ContinuumWaveSetup across =
      wave_setup(kWaveScene, {0.032, 0.042, 1e-3, 2e-6, 250e-6}, FrontSign::kDrive, WaveReading::kSpectrum);
  const double rho = 1600.0;
  const Law law = orthotropic_law(truth[0], truth[1], truth[2], truth[3], rho);
  OrthotropicFitOptions options;
  options.free_c12 = free_c12;
  // The readings' step (the fit holds one step fixed, as continuum_fit.h).
  options.dt_s = 0.45 * std::min(wave_stable_step(law, along), wave_stable_step(turned(law), across));
  const WaveSpeeds a = continuum_reading(law, along, options.dt_s).spectrum;
  const WaveSpeeds c = continuum_reading(turned(law), across, options.dt_s).spectrum;
  Synthetic s{fit_orthotropic_through_continuum(rows_around(a.c_l_m_s, a.c_s_m_s, rho),
                                                rows_around(c.c_l_m_s, c.c_s_m_s, rho), along, across,
                                                {0.25, 0.9 * 4.0e10 / rho}, options),
              truth};
  const ContinuumOrthotropicFit& f = s.fit;
  if (f.C11_Pa && f.C12_Pa)
    std::printf("C11 %.4g C22 %.4g C12 %.4g +- %.2g C66 %.4g (truth %.4g %.4g %.4g %.4g); chi2 %.2g; %d runs, %.1f s\n",
                f.C11_Pa->value, f.C22_Pa->value, f.C12_Pa->value, f.C12_Pa->sigma.value_or(NAN), f.C66_Pa->value,
                truth[0], truth[1], truth[2], truth[3], f.summary.chi2, f.continuum_runs, f.wall_s);
  return s;
}

// 15 % stiffer across than along, coupling 0.2 (the start's is 1/3). With C12 free, the
// direct constants come back, and C12's standard error (from the rows' 1 % spread) is larger
// than C12 itself: the four readings do not determine it.
TEST(OrthotropicFit, FourWaveReadingsDoNotDetermineC12) {
  const double k = 0.2;
  const Synthetic s = fit_synthetic({5.6e10, 4.8e10, k * std::sqrt(5.6e10 * 4.8e10), 1.6e10}, true);
  const ContinuumOrthotropicFit& f = s.fit;
  ASSERT_TRUE(f.C11_Pa && f.C22_Pa && f.C12_Pa && f.C66_Pa);
  EXPECT_NEAR(f.C11_Pa->value / s.truth[0], 1.0, 0.005);
  EXPECT_NEAR(f.C22_Pa->value / s.truth[1], 1.0, 0.005);
  EXPECT_NEAR(f.C66_Pa->value / s.truth[3], 1.0, 0.005);
  ASSERT_TRUE(f.C12_Pa->sigma);
  EXPECT_GT(*f.C12_Pa->sigma, s.truth[2]);
  EXPECT_EQ(f.summary.n_parameters, 4);
}

// Tied (the default), with a truth at the start's coupling: every constant within 0.5 %, the
// four readings reproduced, and standard errors of the mean-error scale.
TEST(OrthotropicFit, RecoversAnOrthotropicLawFromReadingsAlongAndAcross) {
  const Synthetic s = fit_synthetic({5.6e10, 4.8e10, std::sqrt(5.6e10 * 4.8e10) / 3.0, 1.6e10}, false);
  const ContinuumOrthotropicFit& f = s.fit;
  ASSERT_TRUE(f.C11_Pa && f.C22_Pa && f.C12_Pa && f.C66_Pa)
      << (f.summary.diagnostics.empty() ? "" : f.summary.diagnostics[0]);
  EXPECT_NEAR(f.C11_Pa->value / s.truth[0], 1.0, 0.005);
  EXPECT_NEAR(f.C22_Pa->value / s.truth[1], 1.0, 0.005);
  EXPECT_NEAR(f.C12_Pa->value / s.truth[2], 1.0, 0.005);
  EXPECT_NEAR(f.C66_Pa->value / s.truth[3], 1.0, 0.005);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f.continuum_at_fit[i] / f.dem[i], 1.0, 1e-3) << i;
  ASSERT_TRUE(f.C11_Pa->sigma && f.C12_Pa->sigma);
  EXPECT_LT(*f.C11_Pa->sigma / f.C11_Pa->value, 0.05);
  EXPECT_LT(*f.C12_Pa->sigma / f.C12_Pa->value, 0.05);
  EXPECT_EQ(f.summary.n_parameters, 3);
}

}  // namespace
}  // namespace granlab::calibrate
