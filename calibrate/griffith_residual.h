// Residual of one measured strength against Griffith's law with an intrinsic flaw a0 and the
// finite-width correction of a centre crack in a strip of width W (Feddersen):
//
//     sigma_c = K_Ic / (F(a/W) sqrt(pi (a + a0))),     F(a/W) = sqrt(sec(pi a / W))
//
// (F = 1 without a width). Strengths span decades and come without error bars, so the residual
// is taken in log space, which weights every point by its relative misfit:
//
//     r = log K_Ic - log F - 0.5 log(pi (a + a0)) - log sigma_c
//
// Parameters: y = log(K_Ic / (Pa sqrt(m))), and a0 = z * a_ref_m (z of order one).
#pragma once
#include <cmath>

namespace granlab::calibrate {

struct GriffithResidual {
  GriffithResidual(double half_length_m, double strength_Pa, double log_F, double a_ref_m)
      : a_m_(half_length_m), log_strength_(std::log(strength_Pa)), log_F_(log_F),
        a_ref_m_(a_ref_m) {}

  template <typename T>
  bool operator()(const T* const log_K, const T* const z, T* residual) const {
    using std::log;
    const double pi = 3.14159265358979323846;
    residual[0] = log_K[0] - log_F_ - 0.5 * log(pi * (a_m_ + z[0] * a_ref_m_)) - log_strength_;
    return true;
  }

 private:
  double a_m_;
  double log_strength_;
  double log_F_;
  double a_ref_m_;
};

// The pure law, a0 = 0: r = log K_Ic - log F - 0.5 log(pi a) - log sigma_c.
struct PureGriffithResidual {
  PureGriffithResidual(double half_length_m, double strength_Pa, double log_F)
      : log_pi_a_(std::log(3.14159265358979323846 * half_length_m)),
        log_strength_(std::log(strength_Pa)), log_F_(log_F) {}

  template <typename T>
  bool operator()(const T* const log_K, T* residual) const {
    residual[0] = log_K[0] - log_F_ - 0.5 * log_pi_a_ - log_strength_;
    return true;
  }

 private:
  double log_pi_a_;
  double log_strength_;
  double log_F_;
};

// A point-stress (tip-bond) law: the first break happens when the opening stress a distance
// r ahead of the tip reaches a critical stress C. For a centre crack in a wide plate the
// crack-line stress is Westergaard's sigma_yy(x = a + r) = sigma (a + r) / sqrt(2 a r + r^2),
// so
//     sigma_c = C sqrt(2 a r + r^2) / ((a + r) F),
//     r = log C + 0.5 log(2 a r + r^2) - log(a + r) - log F - log sigma_c.
// Its log-log slope tends to -1/2 only for a >> r. Parameters: y = log(C / Pa), r = z a_ref.
struct PointStressResidual {
  PointStressResidual(double half_length_m, double strength_Pa, double log_F, double a_ref_m)
      : a_m_(half_length_m), log_strength_(std::log(strength_Pa)), log_F_(log_F), a_ref_m_(a_ref_m) {}

  template <typename T>
  bool operator()(const T* const log_C, const T* const z, T* residual) const {
    using std::log;
    const T r = z[0] * a_ref_m_;
    residual[0] = log_C[0] + 0.5 * log(2.0 * a_m_ * r + r * r) - log(a_m_ + r) - log_F_ - log_strength_;
    return true;
  }

 private:
  double a_m_;
  double log_strength_;
  double log_F_;
  double a_ref_m_;
};

}  // namespace granlab::calibrate
