#include "analysis/wave_estimators.h"

#include <gsl/gsl_fft_real.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

namespace granlab::analysis {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("wave record: " + what);
}

void validate(const WaveRecord& rec, const EstimatorOptions& opt) {
  require(std::isfinite(rec.dt_s) && rec.dt_s > 0.0, "dt_s must be positive and finite");
  require(std::isfinite(rec.length_m) && rec.length_m > 0.0,
          "length_m must be positive and finite");
  require(std::isfinite(rec.drive_end_s) && rec.drive_end_s >= 0.0,
          "drive_end_s must be non-negative and finite");
  require(!rec.velocity.empty(), "no regions");
  require(rec.velocity.size() == rec.region_height_m.size(),
          "velocity has " + std::to_string(rec.velocity.size()) + " regions but region_height_m has " +
              std::to_string(rec.region_height_m.size()));
  const std::size_t n = rec.velocity.front().size();
  require(n >= opt.min_samples, "histories have " + std::to_string(n) + " samples, need at least " +
                                    std::to_string(opt.min_samples));
  for (std::size_t r = 0; r < rec.velocity.size(); ++r) {
    const auto& v = rec.velocity[r];
    require(v.size() == n, "region " + std::to_string(r) + " has " + std::to_string(v.size()) +
                               " samples, region 0 has " + std::to_string(n));
    require(std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }),
            "region " + std::to_string(r) + " has a non-finite velocity sample");
    require(std::isfinite(rec.region_height_m[r]), "region " + std::to_string(r) + " height is not finite");
  }
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

struct LineFit {
  double slope = kNaN, r2 = kNaN;
};

// Least squares y = a + b x:  b = Sxy / Sxx,  r^2 = Sxy^2 / (Sxx Syy).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 2) return {};
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return {};
  return {sxy / sxx, sxy * sxy / (sxx * syy)};
}

// First index where |v| exceeds `fraction` of the history's largest |v|; n if flat.
std::size_t onset_index(const std::vector<double>& v, double fraction) {
  const double m = max_abs(v);
  if (m <= 0.0) return v.size();
  for (std::size_t k = 0; k < v.size(); ++k)
    if (std::abs(v[k]) > fraction * m) return k;
  return v.size();
}

// Smallest m >= n whose only prime factors are 2, 3 and 5, so GSL's mixed-radix real FFT
// runs in O(m log m) whatever the record length.
std::size_t smooth_length(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

struct FftPlan {
  std::unique_ptr<gsl_fft_real_wavetable, decltype(&gsl_fft_real_wavetable_free)> table;
  std::unique_ptr<gsl_fft_real_workspace, decltype(&gsl_fft_real_workspace_free)> work;
  explicit FftPlan(std::size_t n)
      : table(gsl_fft_real_wavetable_alloc(n), &gsl_fft_real_wavetable_free),
        work(gsl_fft_real_workspace_alloc(n), &gsl_fft_real_workspace_free) {
    if (!table || !work) throw std::runtime_error("GSL FFT allocation failed");
  }
};

// Adds |X_k|^2, k = 0..m/2, of the mean-removed, Hann-windowed signal zero-padded to m.
// Hann: w_j = 0.5 (1 - cos(2 pi j / (n - 1))); its sidelobes (-31 dB) sit far below any
// physical peak threshold, and its main lobe is near-Gaussian, which the log-parabola
// interpolation below exploits.
void add_power_spectrum(const std::vector<double>& x, std::size_t m, const FftPlan& plan,
                        std::vector<double>& power) {
  const std::size_t n = x.size();
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(n);
  std::vector<double> buf(m, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    const double w = 0.5 * (1.0 - std::cos(2.0 * M_PI * static_cast<double>(j) / static_cast<double>(n - 1)));
    buf[j] = w * (x[j] - mean);
  }
  gsl_fft_real_transform(buf.data(), 1, m, plan.table.get(), plan.work.get());
  // Half-complex layout: buf[0] = Re X_0; buf[2k-1], buf[2k] = Re, Im X_k; buf[m-1] = X_{m/2}
  // when m is even.
  power[0] += buf[0] * buf[0];
  for (std::size_t k = 1; k < (m + 1) / 2; ++k)
    power[k] += buf[2 * k - 1] * buf[2 * k - 1] + buf[2 * k] * buf[2 * k];
  if (m % 2 == 0) power[m / 2] += buf[m - 1] * buf[m - 1];
}

}  // namespace

double first_arrival_time_s(const std::vector<double>& v, double dt_s, double peak_search_end_s,
                            double onset_fraction) {
  // The half-maximum of the first peak is used rather than a fixed threshold: in a region
  // average a sharp front becomes a ramp lasting the region's transit time, and the ramp is
  // at half its height when the front passes the region's centre, whatever the region's
  // size, the pulse's amplitude (which doubles at the free top) or the drive's duration.
  const std::size_t k_on = onset_index(v, onset_fraction);
  if (k_on >= v.size()) return kNaN;
  const double s = v[k_on] > 0.0 ? 1.0 : -1.0;
  // The first peak is sought only until the front could have reached the free top, so
  // that no reflection is taken for the incident pulse.
  std::size_t k_end = v.size() - 1;
  if (std::isfinite(peak_search_end_s)) {
    const double k_search = std::ceil(peak_search_end_s / dt_s);
    k_end = std::min(k_end, std::max(k_on + 1, k_search > 0 ? static_cast<std::size_t>(k_search) : 0));
  }
  std::size_t k_peak = k_on;
  for (std::size_t k = k_on; k <= k_end; ++k)
    if (s * v[k] > s * v[k_peak]) k_peak = k;
  const double half = 0.5 * s * v[k_peak];
  std::size_t k = k_peak;
  while (k > 0 && s * v[k] >= half) --k;
  if (s * v[k] >= half) return 0.0;  // the front was already up at t = 0
  const double a = s * v[k], b = s * v[k + 1];
  return (static_cast<double>(k) + (half - a) / (b - a)) * dt_s;
}

double fundamental_period_s(const std::vector<std::vector<double>>& signals, double dt_s,
                            const EstimatorOptions& opt) {
  if (signals.empty() || signals.front().size() < 4) return kNaN;
  const std::size_t n = signals.front().size();
  const std::size_t m = smooth_length(static_cast<std::size_t>(std::max(opt.zero_pad_factor, 1)) * n);
  const FftPlan plan(m);
  std::vector<double> power(m / 2 + 1, 0.0);
  for (const auto& x : signals) add_power_spectrum(x, m, plan, power);

  // Below two cycles per window the Hann main lobe of the (removed) mean still leaks in,
  // and a period that long is not measured anyway.
  const std::size_t k_min = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(2.0 * m / n)));
  std::vector<std::size_t> peaks;
  for (std::size_t k = k_min; k + 1 < power.size(); ++k)
    if (power[k] > power[k - 1] && power[k] >= power[k + 1]) peaks.push_back(k);
  if (peaks.empty()) return kNaN;
  double p_max = 0.0;
  for (std::size_t k : peaks) p_max = std::max(p_max, power[k]);
  if (!(p_max > 0.0)) return kNaN;
  const std::size_t k0 =
      *std::find_if(peaks.begin(), peaks.end(), [&](std::size_t k) { return power[k] >= opt.peak_fraction * p_max; });

  // Sub-bin peak: parabola through ln P at k0-1, k0, k0+1, vertex at
  //   delta = (ln P_- - ln P_+) / (2 (ln P_- - 2 ln P_0 + ln P_+)).
  double delta = 0.0;
  const double pm = power[k0 - 1], p0 = power[k0], pp = power[k0 + 1];
  if (pm > 0.0 && pp > 0.0) {
    const double a = std::log(pm), b = std::log(p0), c = std::log(pp);
    const double den = a - 2.0 * b + c;
    if (den < 0.0) delta = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
  }
  const double f_hz = (static_cast<double>(k0) + delta) / (static_cast<double>(m) * dt_s);
  return 1.0 / f_hz;
}

CycleCount count_cycles(const std::vector<double>& v, double dt_s, double hysteresis_fraction) {
  // The ringing oscillates about its mean (a DEM block may drift slowly), so crossings are
  // of the mean. A crossing is armed once the signal has been below -h and confirmed once it
  // rises above +h; the last zero crossing in between is kept. This rejects noise wiggles
  // about zero and is well defined for pulse trains that rest at zero between pulses.
  CycleCount out;
  if (v.size() < 2) return out;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double h = 0.0;
  for (double x : v) h = std::max(h, std::abs(x - mean));
  if (!(h > 0.0)) return out;
  h *= hysteresis_fraction;
  bool armed = false;
  double pending = kNaN;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    const double a = v[k] - mean, b = v[k + 1] - mean;
    if (a < -h) armed = true;
    if (!armed) continue;
    if (a <= 0.0 && b > 0.0) pending = (static_cast<double>(k) + (-a) / (b - a)) * dt_s;
    if (b > h && std::isfinite(pending)) {
      out.crossing_time_s.push_back(pending);
      armed = false;
      pending = kNaN;
    }
  }
  if (out.crossing_time_s.size() >= 2) {
    out.cycles = static_cast<double>(out.crossing_time_s.size() - 1);
    out.time_s = out.crossing_time_s.back() - out.crossing_time_s.front();
  }
  return out;
}

namespace {

// 1. Arrival regression, h = h0 + c t. Each region's first peak is sought until the
//    front reaches the free top, t_r + (L - h_r) / c, which needs t_r and c: start from
//    the onset times and their speed, then iterate with the half-max arrivals. For the
//    top region, whose average keeps rising as the reflection adds to the incident front,
//    an early t_r ends the search early and halves its own error each pass: iterate to a
//    thousandth of a sample (a bounded number of passes).
// With a drive sign, the arrival reads the motion along the drive only (the other sign
// set to zero); the spectrum and the cycle count read the whole record.
void read_arrivals(const WaveRecord& rec, const EstimatorOptions& opt, WaveSpeeds& out) {
  const std::size_t n_regions = rec.velocity.size();
  const std::size_t n = rec.velocity.front().size();
  const double L = rec.length_m;
  std::vector<std::vector<double>> along;
  if (rec.drive_sign != 0.0) {
    along = rec.velocity;
    for (auto& v : along)
      for (double& x : v)
        if (rec.drive_sign * x < 0.0) x = 0.0;
  }
  const std::vector<std::vector<double>>& front = rec.drive_sign != 0.0 ? along : rec.velocity;
  std::vector<double> t, h;
  auto fit_arrivals = [&](const std::vector<double>& t_all) {
    t.clear();
    h.clear();
    for (std::size_t r = 0; r < n_regions; ++r)
      if (std::isfinite(t_all[r])) {
        t.push_back(t_all[r]);
        h.push_back(rec.region_height_m[r]);
      }
    return fit_line(t, h);
  };
  {
    out.arrival_time_s.assign(n_regions, kNaN);
    for (std::size_t r = 0; r < n_regions; ++r) {
      const std::size_t k = onset_index(front[r], opt.onset_fraction);
      if (k < n) out.arrival_time_s[r] = static_cast<double>(k) * rec.dt_s;
    }
    for (int pass = 0; pass < 40; ++pass) {
      const double c = fit_arrivals(out.arrival_time_s).slope;
      std::vector<double> next(n_regions, kNaN);
      for (std::size_t r = 0; r < n_regions; ++r) {
        const double end = c > 0.0 ? out.arrival_time_s[r] + std::max(L - rec.region_height_m[r], 0.0) / c : kNaN;
        next[r] = first_arrival_time_s(front[r], rec.dt_s, end, opt.onset_fraction);
      }
      double change = 0.0;
      for (std::size_t r = 0; r < n_regions; ++r)
        if (std::isfinite(next[r]) && std::isfinite(out.arrival_time_s[r]))
          change = std::max(change, std::abs(next[r] - out.arrival_time_s[r]));
      out.arrival_time_s = next;
      if (pass > 0 && change < 1e-3 * rec.dt_s) break;
    }
    const LineFit fit = fit_arrivals(out.arrival_time_s);
    out.arrival_valid = t.size() >= 2 && fit.slope > 0.0;
    if (out.arrival_valid) {
      out.arrival_m_s = fit.slope;
      out.arrival_r2 = fit.r2;
    } else {
      out.notes.push_back("arrival: " + std::to_string(t.size()) +
                          " region(s) with a front, or arrival times not increasing with height");
    }
  }
}

// A centred moving average over 2 half + 1 samples, the window cut at the ends.
std::vector<double> moving_average(const std::vector<double>& counted, std::size_t half) {
  std::vector<double> prefix(counted.size() + 1, 0.0);
  for (std::size_t k = 0; k < counted.size(); ++k) prefix[k + 1] = prefix[k] + counted[k];
  std::vector<double> smooth(counted.size());
  for (std::size_t k = 0; k < counted.size(); ++k) {
    const std::size_t lo = k >= half ? k - half : 0, hi = std::min(counted.size(), k + half + 1);
    smooth[k] = (prefix[hi] - prefix[lo]) / double(hi - lo);
  }
  return smooth;
}

}  // namespace

WaveSpeeds estimate_wave_speeds(const WaveRecord& rec, const EstimatorOptions& opt) {
  validate(rec, opt);
  WaveSpeeds out;
  const std::size_t n = rec.velocity.front().size();
  const double L = rec.length_m;

  read_arrivals(rec, opt, out);

  // The free ringing: everything from the first sample at or after the end of the drive.
  const std::size_t k0 = std::min(n, static_cast<std::size_t>(std::ceil(rec.drive_end_s / rec.dt_s - 1e-9)));
  std::vector<std::vector<double>> ringing;
  for (const auto& v : rec.velocity) ringing.emplace_back(v.begin() + static_cast<std::ptrdiff_t>(k0), v.end());
  const bool enough = n - k0 >= opt.min_samples;

  // 2. Spectrum: fixed base, free top, fundamental period T = 4 L / c, so c = 4 L / T.
  out.period_s = enough ? fundamental_period_s(ringing, rec.dt_s, opt) : kNaN;
  out.spectrum_valid = std::isfinite(out.period_s);
  if (out.spectrum_valid)
    out.spectrum_m_s = 4.0 * L / out.period_s;
  else
    out.notes.push_back("spectrum: no significant peak of at least two cycles after the drive");

  // 3. Paper convention on the top region, where the fundamental's mode shape sin(pi h / 2L)
  //    peaks and the free-end doubling makes the ringing largest: c_paper = 2 L n / t.
  const std::size_t top = static_cast<std::size_t>(
      std::max_element(rec.region_height_m.begin(), rec.region_height_m.end()) - rec.region_height_m.begin());
  //    The paper counted the dominant ringing by eye; a granular record carries higher modes
  //    whose extra zero crossings an eye ignores. A centred moving average over a third of
  //    the spectral period (first null at 3 f0, gain 0.83 at f0) does the same before the
  //    count; without a spectral period the raw record is counted.
  std::vector<double> counted = enough ? ringing[top] : std::vector<double>{};
  if (enough && out.spectrum_valid) {
    const std::size_t half = static_cast<std::size_t>(out.period_s / (6.0 * rec.dt_s));
    if (half > 0) counted = moving_average(counted, half);
  }
  const CycleCount cc = enough ? count_cycles(counted, rec.dt_s, opt.hysteresis_fraction) : CycleCount{};
  out.paper_cycles_valid = std::isfinite(cc.cycles) && cc.time_s > 0.0;
  if (out.paper_cycles_valid) {
    out.cycles = cc.cycles;
    out.cycle_time_s = cc.time_s;
    out.paper_cycles_m_s = 2.0 * L * cc.cycles / cc.time_s;
  } else {
    out.notes.push_back("paper cycles: fewer than two upward zero crossings in the top region after the drive");
  }
  return out;
}

}  // namespace granlab::analysis
