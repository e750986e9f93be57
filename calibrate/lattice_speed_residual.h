// Residual of one measured wave speed against a plane stiffness of an orthotropic solid.
//
// Long-wave speeds along the axes of an orthotropic plane-strain solid of bulk density rho:
//
//     c_l along x = sqrt(C11 / rho),   c_l along y = sqrt(C22 / rho),
//     c_s (either axis) = sqrt(C66 / rho)
//
// r = (sqrt(C / rho) - c_measured) / sigma_c, with C = x * C_ref_Pa (x of order one) and
// sigma_c the speed's measurement error.
#pragma once
#include <cmath>

namespace granlab::calibrate {

struct LatticeSpeedResidual {
  LatticeSpeedResidual(double c_m_s, double rho_bulk_kg_m3, double sigma_c_m_s, double C_ref_Pa)
      : c_m_s_(c_m_s), rho_bulk_kg_m3_(rho_bulk_kg_m3), sigma_c_m_s_(sigma_c_m_s),
        C_ref_Pa_(C_ref_Pa) {}

  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    using std::sqrt;
    residual[0] = (sqrt(x[0] * C_ref_Pa_ / rho_bulk_kg_m3_) - c_m_s_) / sigma_c_m_s_;
    return true;
  }

 private:
  double c_m_s_;
  double rho_bulk_kg_m3_;
  double sigma_c_m_s_;
  double C_ref_Pa_;
};

}  // namespace granlab::calibrate
