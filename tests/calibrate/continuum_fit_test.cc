// The through-the-continuum elastic fit (calibrate/continuum_fit.h): on a free-sided block
// the arrival readings are not the plane-wave speeds, so Eqs. 2-3 are biased; the fit through
// the continuum recovers the law that produced the readings.
#include "calibrate/continuum_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace granlab::calibrate {
namespace {

const std::string kWaveScene = std::string(GRANLAB_STUDY_DATA_DIR) + "/continuum/wave_p.toml";

// Arrival: half the paper's block (21 x 32 mm: free sides, the same height), 0.5 mm cells, a
// 2 us drive, 40 us of record (about 3.5 S transits). Spectrum: the paper's block (42 x 32 mm)
// at 1 mm cells (the long-wave reading there is within 0.1 % of 0.5 mm), 250 us of record
// (about four periods of the S fundamental, 4 L / c_s ~ 50-60 us, after the drive).
ContinuumWaveSetup test_block(WaveReading reading = WaveReading::kArrival) {
  if (reading == WaveReading::kSpectrum)
    return wave_setup(kWaveScene, {0.042, 0.032, 1e-3, 2e-6, 250e-6}, FrontSign::kDrive, reading);
  return wave_setup(kWaveScene, {0.021, 0.032, 0.5e-3, 2e-6, 40e-6}, FrontSign::kDrive, reading);
}

// "DEM" readings made by the continuum itself with a known law: three rows spread by about
// 1 % around the continuum's reading, whose mean is that reading exactly.
std::vector<WaveMeasurement> synthetic_rows(const WaveSpeeds& c, double rho) {
  const double d[3][2] = {{0.01, 0.0}, {-0.01, 0.01}, {0.0, -0.01}};
  std::vector<WaveMeasurement> rows;
  for (const auto& e : d) rows.push_back({c.c_l_m_s * (1 + e[0]), c.c_s_m_s * (1 + e[1]), rho});
  return rows;
}

void expect_recovers_the_law(WaveReading reading) {
  const ContinuumWaveSetup setup = test_block(reading);
  const double rho = 1600.0;
  const IsotropicConstants truth{0.33, 2.1e7};  // E = 33.6 GPa
  // The readings and the fit at one time step (the fit holds its step fixed; a different
  // step moves the reading by a sample-scale step of the estimator, not by physics).
  ContinuumFitOptions options;
  options.dt_s = 0.5 * wave_stable_step(truth, rho, setup) * 0.97;
  const ContinuumReading dem = continuum_reading(truth, rho, setup, options.dt_s);
  const ContinuumElasticFit fit = fit_elastic_through_continuum(synthetic_rows(dem.speeds(reading), rho), setup, options);
  ASSERT_TRUE(fit.nu && fit.E_Pa) << (fit.summary.diagnostics.empty() ? "" : fit.summary.diagnostics[0]);
  std::printf("%s: plane-wave fit nu %.4f E %.4g; through the continuum nu %.4f E %.4g (truth %.4f %.4g); %d runs, %.1f s\n",
              to_string(reading), fit.plane_wave.nu->value, fit.plane_wave.E_Pa->value, fit.nu->value, fit.E_Pa->value, truth.nu,
              truth.E_over_rho_m2_s2 * rho, fit.continuum_runs, fit.wall_s);
  // The readings are not plane-wave speeds on this block: Eqs. 2-3 miss the law by more than
  // the test's tolerance (else the test could not tell the two fits apart).
  EXPECT_GT(std::abs(fit.plane_wave.E_Pa->value / (truth.E_over_rho_m2_s2 * rho) - 1), 0.02);
  EXPECT_NEAR(fit.nu->value / truth.nu, 1.0, 0.005);
  EXPECT_NEAR(fit.E_Pa->value / (truth.E_over_rho_m2_s2 * rho), 1.0, 0.005);
  EXPECT_NEAR(fit.continuum_at_fit.c_l_m_s / dem.speeds(reading).c_l_m_s, 1.0, 1e-3);
  EXPECT_NEAR(fit.continuum_at_fit.c_s_m_s / dem.speeds(reading).c_s_m_s, 1.0, 1e-3);
  // Standard errors from the rows' 1 % spread: errors of the mean of that order.
  ASSERT_TRUE(fit.nu->sigma && fit.E_Pa->sigma);
  EXPECT_GT(*fit.E_Pa->sigma, 0.0);
  EXPECT_LT(*fit.E_Pa->sigma / fit.E_Pa->value, 0.1);
  // The law file says how the constants were obtained.
  const Law law = law_from_fit(fit, Provenance{});
  EXPECT_TRUE(law.provenance.fits.contains("elastic_continuum"));
  EXPECT_NE(law_to_json(law).dump().find("through the continuum"), std::string::npos);
}

TEST(ContinuumFit, RecoversTheLawBehindContinuumReadings) { expect_recovers_the_law(WaveReading::kArrival); }

// The same through the spectrum (4 L / T of the block's ringing, the long-wave reading): on a
// free-sided block it is not the plane-wave speed either (the lowest S mode is not a fixed-free
// shear column), and the fit recovers the law all the same.
TEST(ContinuumFit, RecoversTheLawBehindContinuumSpectrumReadings) { expect_recovers_the_law(WaveReading::kSpectrum); }

}  // namespace
}  // namespace granlab::calibrate
