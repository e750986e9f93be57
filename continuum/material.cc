#include "continuum/material.h"

#include <cmath>
#include <sstream>

namespace granlab::continuum {

PlaneElasticity isotropic(double E, double nu, double rho, Plane plane) {
  PlaneElasticity m;
  m.rho_kg_m3 = rho;
  if (plane == Plane::kStrain) {
    const double f = E / ((1.0 + nu) * (1.0 - 2.0 * nu));
    m.C << f * (1 - nu), f * nu, 0, f * nu, f * (1 - nu), 0, 0, 0, f * (1 - 2 * nu) / 2;
  } else {
    const double f = E / (1.0 - nu * nu);
    m.C << f, f * nu, 0, f * nu, f, 0, 0, 0, f * (1 - nu) / 2;
  }
  std::ostringstream s;
  s << "isotropic E=" << E << " Pa nu=" << nu << (plane == Plane::kStrain ? " plane strain" : " plane stress");
  m.description = s.str();
  return m;
}

PlaneElasticity orthotropic(double C11, double C22, double C12, double C66, double rho) {
  PlaneElasticity m;
  m.rho_kg_m3 = rho;
  m.C << C11, C12, 0, C12, C22, 0, 0, 0, C66;
  std::ostringstream s;
  s << "orthotropic C11=" << C11 << " C22=" << C22 << " C12=" << C12 << " C66=" << C66 << " Pa";
  m.description = s.str();
  return m;
}

double p_speed_x(const PlaneElasticity& m) { return std::sqrt(m.C(0, 0) / m.rho_kg_m3); }
double p_speed_y(const PlaneElasticity& m) { return std::sqrt(m.C(1, 1) / m.rho_kg_m3); }
double s_speed(const PlaneElasticity& m) { return std::sqrt(m.C(2, 2) / m.rho_kg_m3); }

double crack_modulus_x(const PlaneElasticity& m) {
  const Eigen::Matrix3d a = m.C.inverse();
  const double inv = std::sqrt(a(0, 0) * a(1, 1) / 2.0) *
                     std::sqrt(std::sqrt(a(1, 1) / a(0, 0)) + (2 * a(0, 1) + a(2, 2)) / (2 * a(0, 0)));
  return 1.0 / inv;
}

}  // namespace granlab::continuum
