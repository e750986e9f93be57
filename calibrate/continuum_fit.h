// Isotropic E, nu of a packing fitted *through the continuum*.
//
// The DEM's wave speeds are arrival readings on a finite, free-sided block. Eqs. 2-3
// (elastic.h) read them as plane-strain plane-wave speeds, which they are not on such a block:
// the continuum with a law of known plane-wave speeds, on the DEM's block, reads other speeds
// (compare.json, "diagnosis"). This fit asks the continuum instead: find E/rho and nu
// (rho_bulk fixed at the DEM's mean) such that the continuum, running the same wave test on
// the same block and read by the same estimator, reproduces the DEM's readings:
//
//     min over (nu, x)  |r|^2,   r = S (c_cont(nu, E/rho = x (E/rho)_0) - c_dem),   c = (c_l, c_s)
//
// c_dem: the mean of the rows (seeds); S^T S = (Sigma / n)^-1, Sigma the rows' 2 x 2 spread
// as in fit_elastic (sample covariance, or standard deviations, or the default relative
// error), so |r|^2 is a chi^2 and ceres::Covariance gives errors of the mean, not rescaled.
// Two residuals, two parameters: at the solution r ~ 0; the fit is there for the values and
// the standard errors. (E/rho)_0 and the start are the plane-wave fit (Eqs. 2-3).
//
// Smoothness. The continuum is deterministic; at a *fixed* time step dt (that of the start
// law, kept for every trial law) its record is a smooth function of (nu, x), so Ceres's
// central numeric differences apply. (With dt a fraction of each law's stable step, the
// drive's end would jump by a step as the law changes.) A trial law whose stable step the
// fixed dt exceeds beyond max_dt_fraction is rejected (the residual returns false).
//
// The reading (FrontSign). The shared arrival estimator takes a region's front to be its
// first excursion above 0.2 of its largest |v|, of either sign. In the S test of a
// free-sided block the top band first moves *against* the drive (a P precursor running up
// the free sides, about 0.2 of the S peak on the paper block), so whether the top band's
// "front" is that precursor or the S front is a knife edge: the continuum flips with the
// mesh (0.5 mm: precursor, +12 % on c_s; 0.75-1 mm: S front), the DEM with the seed and
// height. FrontSign::kDrive reads only motion along the drive (the record with the opposite
// sign set to zero), the same for the DEM and the continuum; kEstimator is the shared
// estimator unchanged.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/wave_estimators.h"
#include "calibrate/elastic.h"
#include "calibrate/estimate.h"
#include "calibrate/law.h"
#include "continuum/scene.h"
#include "core/law.h"

namespace granlab::calibrate {

enum class FrontSign { kEstimator, kDrive };
const char* to_string(FrontSign f);

// Which of the estimator's physical speeds the fit matches (analysis/wave_estimators.h).
// kArrival: the arrival regression of the first front, a short-wavelength reading (the 2 us
// drive's pulse is about two particle spacings long on the paper block at 5000 m/s), so on a
// dispersive packing it carries the lattice's lag (4 % on the regular lattice's 30-row block,
// WaveLab.ArrivalLagIsDispersionAndFallsWithHeight). kSpectrum: c = 4 L / T of the block's
// fundamental ringing, the long-wave limit a dispersion-free continuum is a law for (and what
// a static test sees). Either way DEM and continuum are read alike on the same block.
enum class WaveReading { kArrival, kSpectrum };
const char* to_string(WaveReading r);

// The wave test the continuum repeats: P and S scenes of one block (same geometry, drive and
// record), the estimator's options and the reading.
struct ContinuumWaveSetup {
  continuum::Scene p, s;
  analysis::EstimatorOptions estimator;
  FrontSign front = FrontSign::kDrive;
  WaveReading reading = WaveReading::kArrival;
};

// A block W x H meshed with square-ish cells of about element_m (nx = round(W/h), ny a
// multiple of the band count), driven for drive_s, recorded for duration_s at every step
// (sample_every = 1: the estimator's sample-scale steps are smallest); from the P scene file
// `wave_scene_path` (data/continuum/wave_p.toml), its S twin by experiment.kind = "wave_s".
struct BlockSpec {
  double width_m = 0.0, height_m = 0.0, element_m = 0.0, drive_s = 0.0, duration_s = 0.0;
};
ContinuumWaveSetup wave_setup(const std::string& wave_scene_path, const BlockSpec& block, FrontSign front,
                              WaveReading reading = WaveReading::kArrival);

// The estimator on one record. drive_sign: the sign of the driven motion in the record (P:
// -1, the base moves down; S: +1). kDrive zeroes the samples of the other sign first, so the
// arrival is that of the first front moving with the drive; the spectrum and cycle counts
// are always those of the unmodified record.
analysis::WaveSpeeds read_record(const analysis::WaveRecord& record, double drive_sign, FrontSign front,
                                 const analysis::EstimatorOptions& options = {});

// The continuum's readings of an isotropic plane-strain law on the setup's block.
struct ContinuumReading {
  WaveSpeeds arrival;                 // c_l (P test), c_s (S test): arrival regression
  WaveSpeeds spectrum;                // c_l, c_s: 4 L / T of the P and S ringing
  WaveSpeeds plane_wave;              // the law's plane-wave speeds, sqrt(M/rho), sqrt(G/rho)
  analysis::WaveSpeeds p, s;          // every estimator's numbers (under the setup's reading)
  double dt_s = 0.0, dt_fraction = 0.0;     // the step used, and its fraction of the stable step
  analysis::WaveRecord p_record, s_record;  // the bands' histories (for overlays)
  const WaveSpeeds& speeds(WaveReading reading) const { return reading == WaveReading::kSpectrum ? spectrum : arrival; }
};
// dt_s > 0 fixes the step; dt_s = 0 takes the scenes' dt_fraction of the law's stable step.
ContinuumReading continuum_reading(const IsotropicConstants& law, double rho_kg_m3, const ContinuumWaveSetup& setup,
                                   double dt_s = 0.0);
// The law that overload runs: E = (E/rho) rho, nu, rho.
Law law_of(const IsotropicConstants& law, double rho_kg_m3);

// Several readings at once: their P and S runs side by side on the threads (core/parallel.h),
// every run computed as it would be alone, so each reading is that of continuum_reading. A
// failing run's exception is rethrown after all have ended, the first in task order (P
// before S), as one reading after another would throw it.
struct ReadingTask {
  const Law* law = nullptr;
  const ContinuumWaveSetup* setup = nullptr;
  double dt_s = 0.0;
  double stable_dt_s = 0.0;  // wave_stable_step(*law, *setup) when the caller has it; 0: computed
};
std::vector<ContinuumReading> continuum_readings(const std::vector<ReadingTask>& tasks);

// The element-bound stable step of the setup's mesh for a law (the same for P and S).
double wave_stable_step(const IsotropicConstants& law, double rho_kg_m3, const ContinuumWaveSetup& setup);

// The same for any law the continuum runs (isotropic or orthotropic, continuum/material.h).
ContinuumReading continuum_reading(const Law& law, const ContinuumWaveSetup& setup, double dt_s = 0.0);
double wave_stable_step(const Law& law, const ContinuumWaveSetup& setup);

// The estimator's reading is piecewise smooth: its peak search ends on a whole sample, so the
// reading steps (by up to about h / L, 0.2-0.7 % on the paper block) as the law moves the
// fronts across samples. The central differences therefore use a secant step well above
// that scale (2 %: truncation error of the derivative ~ 4e-4), and the fit stops at a
// function tolerance of 1e-8 rather than chasing the steps.
struct ContinuumFitOptions {
  double relative_step = 0.02;     // central differences: step = relative_step * |parameter|
  double max_dt_fraction = 0.9;    // of a trial law's stable step
  int max_iterations = 20;
  double function_tolerance = 1e-8;
  // Stop once chi^2 = |r|^2 is below this: the continuum then matches the DEM's mean to
  // 1e-2 of its error of the mean, far inside the estimator's sample-scale steps.
  double chi2_target = 1e-4;
  int fixed_point_passes = 2;      // geometry-factor passes before Ceres (continuum_fit.cc)
  double dt_s = 0.0;               // the fixed step; 0: the scenes' fraction of the start law's
  ElasticOptions elastic;          // the weights of the plane-wave fit, shared
};

struct ContinuumElasticFit {
  ElasticFit plane_wave;                        // Eqs. 2-3 on the same rows: the start and the weights
  std::optional<Estimate> nu, E_over_rho_m2_s2, E_Pa;
  Estimate rho_bulk_kg_m3;                      // the DEM's mean (fixed in the fit)
  Estimate c_l_m_s, c_s_m_s;                    // the DEM's mean readings (the targets)
  WaveSpeeds continuum_at_start, continuum_at_fit;   // the continuum's readings of each law
  WaveSpeeds plane_wave_at_fit;                 // the fitted law's plane-wave speeds
  double dt_s = 0.0;                            // the fixed step of every run
  int continuum_runs = 0;                       // wave runs (P + S count as 2)
  double wall_s = 0.0;
  std::string reading;                          // what the speeds are, in words
  FitSummary summary;
};

ContinuumElasticFit fit_elastic_through_continuum(const std::vector<WaveMeasurement>& rows,
                                                  const ContinuumWaveSetup& setup,
                                                  const ContinuumFitOptions& options = {});

// The law (E_Pa, nu, rho_bulk), the fit's details under provenance.fits["elastic_continuum"].
Law law_from_fit(const ContinuumElasticFit& fit, Provenance provenance);
nlohmann::json fit_to_json(const ContinuumElasticFit& fit);

}  // namespace granlab::calibrate
