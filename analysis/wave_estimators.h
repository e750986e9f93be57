// Wave-speed estimators shared by the DEM and the continuum solver (one analysis code for
// both). Input: region-averaged velocity histories of a column driven at its base and free
// at its top (docs/physics.md section 6.1).
//
// Three independent estimators, each stated in its own convention:
//   arrival   physical speed: least-squares slope of region height against the time the
//             first pulse front reaches half its first peak in that region;
//   spectrum  physical speed: c = 4 L / T, T the fundamental (lowest significant) period of
//             the summed Hann-windowed power spectra of the free ringing after the drive;
//   paper     the paper's convention: c = 2 L n / t, n complete cycles of the top region's
//             ringing in time t (one cycle taken as one round trip 2L). For a clean
//             fixed-free resonance this is half the physical speed.
//
// Failure policy. A malformed record (non-positive dt or L, region count mismatch, ragged
// or too-short histories, non-finite samples) throws std::invalid_argument naming the
// problem. A well-formed record from which an estimator cannot get a number (flat signal,
// no arrival, no resolvable peak, fewer than two zero crossings) sets that estimator's
// numbers to NaN, its *_valid flag to false and adds a sentence to `notes`; the other
// estimators are unaffected. Estimators do no I/O.
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace granlab::analysis {

struct WaveRecord {
  double dt_s = 0.0;                          // sample interval of every history
  double length_m = 0.0;                      // column height L, driven base to free top
  double drive_end_s = 0.0;                   // time at which the base drive stops
  std::vector<double> region_height_m;        // centre of each region above the driven base
  std::vector<std::vector<double>> velocity;  // velocity[r][k] at t = k * dt_s
  // The sign of the driven motion in the records (+1, -1), or 0 for either. With a sign,
  // the arrival estimator reads the first front moving *with* the drive: on a free-sided
  // block a precursor moving against it (a P front running up the free sides in an S test,
  // about 0.2 of the S peak on the paper's block) would otherwise be timed as the front
  // whenever it crosses the onset level, a knife edge that flips with mesh, seed and height.
  double drive_sign = 0.0;
};

struct EstimatorOptions {
  // Arrival: a region's front is detected where |v| first exceeds onset_fraction of that
  // region's largest |v| (with a drive sign: where s v first exceeds it of the largest s v);
  // its arrival is where the front reaches half its first peak.
  double onset_fraction = 0.2;
  // Spectrum: the fundamental is the lowest local maximum of the summed power spectrum
  // whose power is at least peak_fraction of the largest peak.
  double peak_fraction = 0.15;
  int zero_pad_factor = 8;  // padded length >= zero_pad_factor * samples (2,3,5-smooth)
  // Cycles: an upward zero crossing counts only after the signal has been below
  // -hysteresis_fraction * max|v| and is confirmed by rising above +hysteresis_fraction.
  double hysteresis_fraction = 0.1;
  std::size_t min_samples = 16;  // per history; fewer throws std::invalid_argument
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct WaveSpeeds {
  // Physical speeds (what a continuum must reproduce).
  double arrival_m_s = kNaN;   // slope of height against first-arrival time, regression
  double arrival_r2 = kNaN;    // coefficient of determination of that regression
  std::vector<double> arrival_time_s;  // per region (NaN where no front was found)
  double spectrum_m_s = kNaN;  // 4 L / T, T the fundamental period from the spectrum
  double period_s = kNaN;
  // The paper's convention: one cycle of the ringing taken as one round trip 2L.
  double paper_cycles_m_s = kNaN;  // 2 L * cycles / time
  double cycles = kNaN;
  double cycle_time_s = kNaN;

  bool arrival_valid = false;       // >= 2 regions with a front and a positive slope
  bool spectrum_valid = false;      // a significant peak of >= 2 cycles in the window
  bool paper_cycles_valid = false;  // >= 2 confirmed upward zero crossings
  std::vector<std::string> notes;   // why an estimator is invalid; empty when all are valid
};

// All three estimators on one record. Throws std::invalid_argument on a malformed record.
WaveSpeeds estimate_wave_speeds(const WaveRecord& record, const EstimatorOptions& options = {});

// --- The building blocks, usable on their own (no validation beyond what each needs). ---

// Time at which the first pulse front of `v` reaches half its first peak (linear
// interpolation between samples), the peak sought from the onset (|v| above onset_fraction
// of max |v|) to peak_search_end_s (NaN: to the end). NaN if the history is flat.
double first_arrival_time_s(const std::vector<double>& v, double dt_s, double peak_search_end_s,
                            double onset_fraction = EstimatorOptions{}.onset_fraction);

// Fundamental period of the summed power spectra of `signals` (each mean-removed,
// Hann-windowed and zero-padded); NaN when no significant peak of >= 2 cycles exists.
double fundamental_period_s(const std::vector<std::vector<double>>& signals, double dt_s,
                            const EstimatorOptions& options = {});

struct CycleCount {
  double cycles = kNaN;  // complete cycles between the first and last used crossing
  double time_s = kNaN;  // their time span
  std::vector<double> crossing_time_s;  // confirmed upward zero crossings, from t = 0
};
// Upward zero crossings of `v` (mean-removed, with hysteresis), from the sample at t = 0.
CycleCount count_cycles(const std::vector<double>& v, double dt_s,
                        double hysteresis_fraction = EstimatorOptions{}.hysteresis_fraction);

}  // namespace granlab::analysis
