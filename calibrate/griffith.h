// Strength against crack length: Griffith's law with an intrinsic flaw, and a free-exponent
// size law, for a centre crack of half-length a in a strip of width W.
//
//     griffith:       sigma_c = K_Ic / (F sqrt(pi (a + a0)))        (griffith_residual.h)
//     griffith_pure:  the same with a0 = 0
//     power:          sigma_c = A a^-m / F                          (power_law_residual.h)
//     power_a0:       sigma_c = A (a + a0)^-m / F
//     point_stress:   sigma_c = C sqrt(2 a r + r^2) / ((a + r) F)   (the opening stress at a
//                     distance r ahead of the tip reaches C; griffith_residual.h)
//
// F = sqrt(sec(pi a / W)) (Feddersen) when the row has a width, else 1. The correction uses the
// measured a, not a + a0 (a0 is a material length, not part of the geometry).
//
// Strengths span decades and carry no error bars: the fits are in log space (every point
// weighted by its relative misfit; a log residual of 0.05 is a 5 % misfit), with unit weights,
// and the standard errors are from ceres::Covariance (DENSE_SVD) scaled by the reduced chi^2
// (the residual variance). With a robust loss the chi^2 is the robustified one (2 x cost) and
// the Jacobian the loss-corrected one (Ceres's default), so the errors are approximate.
// Robust losses: Huber or Cauchy with `loss_scale` in log units (default 0.05: points beyond
// about 5 % misfit are down-weighted).
//
// Rows with a = 0 (intact samples) enter only the models with a0 (their strength is
// K_Ic / sqrt(pi a0)); they need a0 > 0, and a0 > -min(a) always (bound).
//
// The Griffith regime: the smallest measured half-length a* such that the pure law, with K_Ic
// refitted (log-space least squares, closed form) on the points with a >= a*, predicts every one
// of them within `regime_tolerance` (5 %); at least `regime_min_points` points (3). Refitting
// rather than reusing the full fit's K_Ic answers the question of the paper: from which length
// does the slope -1/2 hold, whatever the small-crack points do.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "calibrate/estimate.h"

namespace granlab::calibrate {

struct CrackStrength {
  double half_length_m = 0.0;       // a >= 0
  double strength_Pa = 0.0;         // > 0
  std::optional<double> width_m;    // W > 2a: finite-width correction
};

struct GriffithData {
  std::string path;
  std::vector<CrackStrength> rows;
  std::vector<long long> seeds;
  std::vector<std::string> ignored_columns;
};

// CSV with header `half_length_m,strength_Pa` and optional `width_m`, `seed`. `width_m`, when
// given, applies to every row and requires the file to have no width_m column.
GriffithData read_griffith_csv(const std::string& path, std::optional<double> width_m = std::nullopt);

enum class RobustLoss { kNone, kHuber, kCauchy };

struct GriffithOptions {
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale = 0.05;        // in log-strength units
  double regime_tolerance = 0.05;  // relative
  int regime_min_points = 3;
};

struct StrengthLawFit {
  std::string model;                        // griffith, griffith_pure, power, power_a0
  int n_points = 0;
  std::optional<Estimate> K_Ic_Pa_sqrt_m;   // griffith models
  std::optional<Estimate> A;                // power models, Pa m^m
  std::optional<Estimate> m;                // power models
  std::optional<Estimate> a0_m;             // models with a0
  std::optional<Estimate> C_Pa, r_m;        // point_stress: critical stress and its distance
  std::optional<double> rms_log_residual;
  FitSummary summary;
};

struct GriffithRegime {
  double min_half_length_m = 0.0;
  double K_Ic_Pa_sqrt_m = 0.0;  // refitted on the tail
  int n_points = 0;
  double max_relative_error = 0.0;
};

struct GriffithFit {
  int n_rows = 0;
  bool finite_width = false;
  StrengthLawFit griffith, griffith_pure, power, power_a0, point_stress;
  std::optional<GriffithRegime> regime;
  std::vector<std::string> diagnostics;  // about the data and the regime; each fit has its own
};

GriffithFit fit_griffith(const std::vector<CrackStrength>& rows, const GriffithOptions& options = {});

// F(a/W) = sqrt(sec(pi a / W)), 1 without a width. Requires 0 <= a < W/2.
double feddersen_factor(double half_length_m, std::optional<double> width_m);

// sigma_c = K_Ic / (F(a/W) sqrt(pi (a + a0))).
double griffith_strength(double K_Ic_Pa_sqrt_m, double a0_m, double half_length_m,
                         std::optional<double> width_m = std::nullopt);

// sigma_c = C sqrt(2 a r + r^2) / ((a + r) F(a/W)).
double point_stress_strength(double C_Pa, double r_m, double half_length_m,
                             std::optional<double> width_m = std::nullopt);

}  // namespace granlab::calibrate
