// Residual of one measured strength against a free-exponent size law (Griffith is m = 1/2,
// A = K_Ic / sqrt(pi)), with the same finite-width factor F(a/W) as griffith_residual.h:
//
//     sigma_c = A (a + a0)^-m / F(a/W)
//
// In log space (relative misfit; see griffith_residual.h):
//
//     r = log A - m log(a + a0) - log F - log sigma_c
//
// Parameters: y = log(A / (Pa m^m)), m, and a0 = z * a_ref_m. PowerLawResidual fixes a0 = 0.
#pragma once
#include <cmath>

namespace granlab::calibrate {

struct PowerLawA0Residual {
  PowerLawA0Residual(double half_length_m, double strength_Pa, double log_F, double a_ref_m)
      : a_m_(half_length_m), log_strength_(std::log(strength_Pa)), log_F_(log_F),
        a_ref_m_(a_ref_m) {}

  template <typename T>
  bool operator()(const T* const log_A, const T* const m, const T* const z, T* residual) const {
    using std::log;
    residual[0] = log_A[0] - m[0] * log(a_m_ + z[0] * a_ref_m_) - log_F_ - log_strength_;
    return true;
  }

 private:
  double a_m_;
  double log_strength_;
  double log_F_;
  double a_ref_m_;
};

struct PowerLawResidual {
  PowerLawResidual(double half_length_m, double strength_Pa, double log_F)
      : log_a_(std::log(half_length_m)), log_strength_(std::log(strength_Pa)), log_F_(log_F) {}

  template <typename T>
  bool operator()(const T* const log_A, const T* const m, T* residual) const {
    residual[0] = log_A[0] - m[0] * log_a_ - log_F_ - log_strength_;
    return true;
  }

 private:
  double log_a_;
  double log_strength_;
  double log_F_;
};

}  // namespace granlab::calibrate
