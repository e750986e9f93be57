// Verification of the wave-speed estimators against two 1D models of the paper's column
// (driven base, free top) whose wave speed is known exactly:
//   - the d'Alembert solution of the elastic column, exact and non-dispersive;
//   - a chain of N = 200 masses and springs integrated by velocity Verlet, dispersive, with
//     a front that rings like a DEM front does.
// Both are sampled as the DEM is: six contiguous regions, each averaged over its height.
#include "analysis/wave_estimators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace granlab::analysis {
namespace {

constexpr double kL = 0.032;   // column height (paper: 32 mm)
constexpr double kV = -10.0;   // base velocity during the drive (paper: down at 10 m/s)
constexpr int kRegions = 6;

struct Column {
  double c_m_s = 2000.0;
  double drive_s = 4e-6;      // pulse length c * drive = 8 mm, longer than a region (5.3 mm)
  double dt_s = 5e-8;
  double duration_s = 1.28e-3;  // 20 fundamental periods 4 L / c at c = 2000 m/s
};

// d'Alembert solution. The base imposes d(t) (V for 0 <= t < drive, then 0); the wave
// reflects at the free top with the same velocity sign (velocity doubles there) and at the
// held base with the opposite sign, so
//   v(x, t) = sum_n (-1)^n [ d(t - (2 n L + x) / c) + d(t - (2 (n + 1) L - x) / c) ].
// Each term is V on an x-interval of length c * drive; the region average over [a, b] is
// the signed sum of the overlaps of those intervals with [a, b], divided by b - a (exact,
// so the estimators are tested rather than the quadrature of the test).
double dalembert_region_average(const Column& col, double a, double b, double t) {
  const double ct = col.c_m_s * t, ctau = col.c_m_s * col.drive_s;
  auto overlap = [&](double lo, double hi) { return std::max(0.0, std::min(hi, b) - std::max(lo, a)); };
  double sum = 0.0;
  for (int n = 0; 2 * n * kL <= ct; ++n) {
    const double sign = n % 2 == 0 ? 1.0 : -1.0;
    const double front_up = ct - 2 * n * kL;              // incident: x in (front - c tau, front]
    const double front_down = 2 * (n + 1) * kL - ct;      // reflected: x in [front, front + c tau)
    sum += sign * (overlap(front_up - ctau, front_up) + overlap(front_down, front_down + ctau));
  }
  return kV * sum / (b - a);
}

WaveRecord sample_regions(const Column& col, double dt_s, std::size_t n_samples,
                          const std::vector<std::vector<double>>& velocity) {
  WaveRecord rec;
  rec.dt_s = dt_s;
  rec.length_m = kL;
  rec.drive_end_s = col.drive_s;
  for (int r = 0; r < kRegions; ++r) rec.region_height_m.push_back((r + 0.5) * kL / kRegions);
  rec.velocity = velocity;
  return rec;
}

WaveRecord dalembert_record(const Column& col) {
  const auto n = static_cast<std::size_t>(std::round(col.duration_s / col.dt_s));
  std::vector<std::vector<double>> v(kRegions, std::vector<double>(n, 0.0));
  for (int r = 0; r < kRegions; ++r)
    for (std::size_t k = 0; k < n; ++k)
      v[r][k] = dalembert_region_average(col, r * kL / kRegions, (r + 1) * kL / kRegions, k * col.dt_s);
  return sample_regions(col, col.dt_s, n, v);
}

// Chain: mass 0 at the base follows the drive, masses 1..N are free, spacing a. The
// long-wave speed is c = a sqrt(k / m); the free end of the last spring-mass cell sits half
// a spacing beyond the last mass, so the chain's column height is (N + 1/2) a = L.
// Velocity Verlet at dt = 0.25 sqrt(m / k), well inside the stability limit 2 / w_max.
WaveRecord chain_record(const Column& col) {
  constexpr int kN = 200;
  const double a = kL / (kN + 0.5);
  const double w0 = col.c_m_s / a;  // sqrt(k / m); work per unit mass, m = 1
  const double k_spring = w0 * w0;
  const double dt = 0.25 / w0;
  const int record_every = std::max(1, static_cast<int>(std::round(col.dt_s / dt)));
  const double dt_rec = record_every * dt;
  const auto steps = static_cast<std::size_t>(col.duration_s / dt);
  std::vector<double> u(kN + 1, 0.0), v(kN + 1, 0.0), f(kN + 1, 0.0);
  auto forces = [&] {
    for (int i = 1; i <= kN; ++i) {
      const double left = k_spring * (u[i - 1] - u[i]);
      const double right = i < kN ? k_spring * (u[i + 1] - u[i]) : 0.0;
      f[i] = left + right;
    }
  };
  auto drive = [&](double t) { return t < col.drive_s ? kV : 0.0; };
  std::vector<std::vector<double>> hist(kRegions);
  auto record = [&] {
    for (int r = 0; r < kRegions; ++r) {
      double sum = 0.0;
      int count = 0;
      for (int i = 0; i <= kN; ++i) {
        const double x = i * a;
        if (x >= r * kL / kRegions && x < (r + 1) * kL / kRegions) sum += v[i], ++count;
      }
      hist[r].push_back(sum / count);
    }
  };
  forces();
  for (std::size_t s = 0; s < steps; ++s) {
    if (s % record_every == 0) record();
    const double t = s * dt;
    for (int i = 1; i <= kN; ++i) v[i] += 0.5 * dt * f[i];
    for (int i = 1; i <= kN; ++i) u[i] += dt * v[i];
    // The base moves at the drive's velocity over the step (midpoint value).
    u[0] += dt * drive(t + 0.5 * dt);
    v[0] = drive(t + dt);
    forces();
    for (int i = 1; i <= kN; ++i) v[i] += 0.5 * dt * f[i];
  }
  return sample_regions(col, dt_rec, hist[0].size(), hist);
}

// --- Synthetic d'Alembert column ---------------------------------------------------------

TEST(WaveEstimatorsDalembert, AllThreeEstimatorsRecoverTheSpeed) {
  const Column col;
  const WaveSpeeds w = estimate_wave_speeds(dalembert_record(col));
  ASSERT_TRUE(w.arrival_valid && w.spectrum_valid && w.paper_cycles_valid);
  EXPECT_TRUE(w.notes.empty());
  // The ringing after the drive is exactly periodic with T = 4 L / c: a Hann-windowed,
  // interpolated spectral peak lands within 1 % (in practice far closer).
  EXPECT_NEAR(w.spectrum_m_s / col.c_m_s, 1.0, 0.01);
  EXPECT_NEAR(w.period_s, 4 * kL / col.c_m_s, 0.01 * 4 * kL / col.c_m_s);
  // Half-max arrivals track the front through each region's centre to a sample (next test);
  // over six regions spanning 14 us of travel that is far inside 2 %.
  EXPECT_NEAR(w.arrival_m_s / col.c_m_s, 1.0, 0.02);
  EXPECT_GT(w.arrival_r2, 0.999);  // a non-dispersive front moves at constant speed
  // One cycle of the ringing is 4 L / c, so the paper's 2 L n / t is c / 2; counting is
  // exact to a sample over ~19 cycles: 3 %.
  EXPECT_NEAR(w.paper_cycles_m_s / (0.5 * col.c_m_s), 1.0, 0.03);
  EXPECT_GE(w.cycles, 15.0);
}

TEST(WaveEstimatorsDalembert, ArrivalTimesAreTheFrontAtEachRegionCentre) {
  const Column col;
  const WaveRecord rec = dalembert_record(col);
  const WaveSpeeds w = estimate_wave_speeds(rec);
  ASSERT_EQ(w.arrival_time_s.size(), static_cast<std::size_t>(kRegions));
  // The region average ramps linearly to V while the front crosses the region, so its
  // half-max is the front at the region's centre, h / c. In the top region the reflection
  // keeps the ramp rising past V; the peak search stops when the front reaches the top,
  // rounded to a sample: one sample for every region.
  for (int r = 0; r < kRegions; ++r)
    EXPECT_NEAR(w.arrival_time_s[r], rec.region_height_m[r] / col.c_m_s, 1.01 * col.dt_s) << "region " << r;
}

TEST(WaveEstimatorsDalembert, ScalingVelocitiesChangesNothing) {
  // Every estimator is a statement about times; amplitude (and, for the arrival and
  // spectrum estimators, sign) cannot matter.
  const Column col;
  const WaveRecord rec = dalembert_record(col);
  const WaveSpeeds ref = estimate_wave_speeds(rec);
  for (double scale : {3.7, -0.02}) {
    WaveRecord scaled = rec;
    for (auto& v : scaled.velocity)
      for (double& x : v) x *= scale;
    const WaveSpeeds w = estimate_wave_speeds(scaled);
    EXPECT_NEAR(w.arrival_m_s, ref.arrival_m_s, 1e-9 * ref.arrival_m_s) << "scale " << scale;
    EXPECT_NEAR(w.spectrum_m_s, ref.spectrum_m_s, 1e-9 * ref.spectrum_m_s) << "scale " << scale;
    if (scale > 0)
      EXPECT_NEAR(w.paper_cycles_m_s, ref.paper_cycles_m_s, 1e-9 * ref.paper_cycles_m_s);
    else  // upward crossings become the old downward ones: the same period, to a sample
      EXPECT_NEAR(w.paper_cycles_m_s, ref.paper_cycles_m_s, 0.01 * ref.paper_cycles_m_s);
  }
}

TEST(WaveEstimatorsDalembert, CompressingTimeBySqrt2ScalesSpeedsBySqrt2) {
  // Doubling E_b multiplies c by sqrt 2: the record is the same one on a time axis
  // compressed by 1/sqrt 2 but sampled at the same dt and for the same duration, so the
  // period falls at a different sub-bin position. The ratio must be sqrt 2 to 0.1 %.
  Column slow;
  Column fast = slow;
  fast.c_m_s *= std::sqrt(2.0);
  fast.drive_s /= std::sqrt(2.0);
  const WaveSpeeds ws = estimate_wave_speeds(dalembert_record(slow));
  const WaveSpeeds wf = estimate_wave_speeds(dalembert_record(fast));
  EXPECT_NEAR(wf.spectrum_m_s / ws.spectrum_m_s, std::sqrt(2.0), 0.001 * std::sqrt(2.0));
  EXPECT_NEAR(wf.arrival_m_s / ws.arrival_m_s, std::sqrt(2.0), 0.02 * std::sqrt(2.0));
}

// --- Dispersive mass-spring chain ---------------------------------------------------------

TEST(WaveEstimatorsChain, DispersiveChainGivesTheLongWaveSpeed) {
  const Column col;
  const WaveSpeeds w = estimate_wave_speeds(chain_record(col));
  ASSERT_TRUE(w.arrival_valid && w.spectrum_valid && w.paper_cycles_valid);
  // The fundamental's wavelength is 4 L = 800 spacings: its phase speed differs from the
  // long-wave c by (pi / 1600)^2 / 6 ~ 1e-6, so the spectrum must give c within 1 %.
  EXPECT_NEAR(w.spectrum_m_s / col.c_m_s, 1.0, 0.01);
  // The front of the rectangular pulse spreads (Airy ringing) but its half-max travels at
  // c: 2 %.
  EXPECT_NEAR(w.arrival_m_s / col.c_m_s, 1.0, 0.02);
  EXPECT_GT(w.arrival_r2, 0.99);
  // Dispersed high modes ride on the ringing; hysteresis keeps them from adding crossings:
  // the paper convention stays c / 2 within 3 %.
  EXPECT_NEAR(w.paper_cycles_m_s / (0.5 * col.c_m_s), 1.0, 0.03);
}

// --- Building blocks ----------------------------------------------------------------------

std::vector<double> sines(std::size_t n, double dt, const std::vector<std::pair<double, double>>& amp_period) {
  std::vector<double> v(n, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    for (auto [amp, period] : amp_period) v[k] += amp * std::sin(2 * M_PI * k * dt / period + 0.3);
  return v;
}

TEST(FundamentalPeriod, PureSinusoidToOneThousandthWithInterpolation) {
  // 12.4 cycles and 8x zero padding put bins 1 % of f apart, so the nearest bin alone could
  // be 0.5 % off: 0.1 % needs the sub-bin interpolation to work.
  const double dt = 1e-6, period = 37.37e-6;
  const auto v = sines(static_cast<std::size_t>(12.4 * period / dt), dt, {{1.0, period}});
  EXPECT_NEAR(fundamental_period_s({v}, dt), period, 1e-3 * period);
  // Any length works (mixed radix): a prime number of samples.
  const auto w = sines(463, dt, {{1.0, period}});
  EXPECT_NEAR(fundamental_period_s({w}, dt), period, 1e-3 * period);
}

TEST(FundamentalPeriod, LowestSignificantPeakNotTheLargest) {
  const double dt = 1e-6, period = 50e-6;
  // Fundamental with a quarter of the power of its third harmonic: still the answer.
  const auto v = sines(4000, dt, {{0.5, period}, {1.0, period / 3}});
  EXPECT_NEAR(fundamental_period_s({v}, dt), period, 1e-3 * period);
  // A low-frequency line below the 15 % power threshold (0.3^2 = 9 %) is ignored.
  const auto w = sines(4000, dt, {{0.3, 3 * period}, {1.0, period}});
  EXPECT_NEAR(fundamental_period_s({w}, dt), period, 1e-3 * period);
}

TEST(CountCycles, SinusoidCrossingsAreOnePeriodApart) {
  const double dt = 1e-6, period = 37.37e-6;
  const auto v = sines(1000, dt, {{2.0, period}});
  const CycleCount cc = count_cycles(v, dt);
  ASSERT_GE(cc.crossing_time_s.size(), 2u);
  EXPECT_EQ(cc.cycles, std::floor((1000 * dt - cc.crossing_time_s.front()) / period));
  // Linear interpolation of a sampled sine near its zero: error ~ (w dt)^2 / 6 of a step.
  EXPECT_NEAR(cc.time_s / cc.cycles, period, 1e-3 * period);
}

// --- Edge cases ---------------------------------------------------------------------------

WaveRecord small_record() {
  Column col;
  col.duration_s = 0.3e-3;
  return dalembert_record(col);
}

TEST(WaveEstimatorsEdges, MalformedRecordsThrow) {
  const WaveRecord good = small_record();
  EXPECT_NO_THROW(estimate_wave_speeds(good));
  auto expect_throw = [](WaveRecord r) { EXPECT_THROW(estimate_wave_speeds(r), std::invalid_argument); };
  WaveRecord r = good;
  r.dt_s = 0.0;
  expect_throw(r);
  r = good;
  r.length_m = -1.0;
  expect_throw(r);
  r = good;
  r.region_height_m.pop_back();
  expect_throw(r);
  r = good;
  r.velocity[2].pop_back();
  expect_throw(r);
  r = good;
  r.velocity[1][10] = std::nan("");
  expect_throw(r);
  r = good;
  for (auto& v : r.velocity) v.resize(5);
  expect_throw(r);
  expect_throw(WaveRecord{});
}

TEST(WaveEstimatorsEdges, FlatSignalGivesNaNAndFlagsNotACrash) {
  WaveRecord r = small_record();
  for (auto& v : r.velocity) std::fill(v.begin(), v.end(), 0.0);
  const WaveSpeeds w = estimate_wave_speeds(r);
  EXPECT_FALSE(w.arrival_valid || w.spectrum_valid || w.paper_cycles_valid);
  EXPECT_TRUE(std::isnan(w.arrival_m_s) && std::isnan(w.spectrum_m_s) && std::isnan(w.paper_cycles_m_s));
  EXPECT_EQ(w.notes.size(), 3u);
}

TEST(WaveEstimatorsEdges, DeadRegionIsSkippedAndDriveBeyondRecordInvalidatesRinging) {
  const Column col;
  WaveRecord r = small_record();
  std::fill(r.velocity[3].begin(), r.velocity[3].end(), 0.0);
  WaveSpeeds w = estimate_wave_speeds(r);
  EXPECT_TRUE(std::isnan(w.arrival_time_s[3]));
  ASSERT_TRUE(w.arrival_valid);
  EXPECT_NEAR(w.arrival_m_s / col.c_m_s, 1.0, 0.02);

  r = small_record();
  r.drive_end_s = 1.0;  // after the record ends: no ringing to analyse
  w = estimate_wave_speeds(r);
  EXPECT_TRUE(w.arrival_valid);
  EXPECT_FALSE(w.spectrum_valid || w.paper_cycles_valid);
  EXPECT_TRUE(std::isnan(w.period_s) && std::isnan(w.cycles));
  EXPECT_EQ(w.notes.size(), 2u);
}

}  // namespace
// A region whose first excursion opposes the drive (a P precursor in an S test): without a
// drive sign the arrival estimator takes it for the front when it exceeds the onset
// fraction; with the sign it takes the front moving with the drive. Fronts are ramps reaching 1 at t = h / c.
TEST(WaveEstimators, DriveSignArrivalSkipsAnOpposingPrecursor) {
  const double c = 2000.0, L = 0.03, dt = 1e-8;
  analysis::WaveRecord rec;
  rec.dt_s = dt;
  rec.length_m = L;
  rec.drive_end_s = 2e-6;
  const int n = 4000;
  for (int r = 0; r < 6; ++r) {
    const double h = L * (r + 0.5) / 6, t_front = h / c;
    rec.region_height_m.push_back(h);
    std::vector<double> v(n);
    for (int k = 0; k < n; ++k) {
      const double t = k * dt;
      v[k] = std::clamp((t - t_front) / 1e-6 + 0.5, 0.0, 1.0);  // half height at t = h / c
      if (r == 5 && t > 0.5 * t_front && t < t_front - 1e-6) v[k] = -0.3;  // a precursor of 0.3
    }
    rec.velocity.push_back(v);
  }
  const analysis::WaveSpeeds shared = analysis::estimate_wave_speeds(rec);
  rec.drive_sign = +1.0;
  const analysis::WaveSpeeds drive = analysis::estimate_wave_speeds(rec);
  EXPECT_NEAR(drive.arrival_m_s / c, 1.0, 0.01) << drive.arrival_m_s;
  EXPECT_GT(shared.arrival_m_s / c, 1.05) << shared.arrival_m_s;
  EXPECT_DOUBLE_EQ(drive.spectrum_m_s, shared.spectrum_m_s);
}

}  // namespace granlab::analysis
