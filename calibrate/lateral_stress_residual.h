// Residual of a quasi-static uniaxial-strain test against the coupling stiffness C12.
//
// Under uniaxial strain eps_yy (eps_xx = 0, no shear) an orthotropic plane solid carries the
// lateral stress
//
//     sigma_xx = C12 * eps_yy
//
// r = (C12 eps_yy - sigma_xx_measured) / (C_ref_Pa * eps_scale), with C12 = x * C_ref_Pa. The
// tests come without error bars: the weights are uniform and the covariance is scaled by the
// reduced chi^2 (see lattice.h).
#pragma once

namespace granlab::calibrate {

struct LateralStressResidual {
  LateralStressResidual(double strain_yy, double stress_xx_Pa, double C_ref_Pa, double eps_scale)
      : strain_yy_(strain_yy), stress_xx_Pa_(stress_xx_Pa), C_ref_Pa_(C_ref_Pa),
        eps_scale_(eps_scale) {}

  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    residual[0] = (x[0] * strain_yy_ - stress_xx_Pa_ / C_ref_Pa_) / eps_scale_;
    return true;
  }

 private:
  double strain_yy_;
  double stress_xx_Pa_;
  double C_ref_Pa_;
  double eps_scale_;
};

}  // namespace granlab::calibrate
