#include "continuum/material.h"

#include <cmath>
#include <sstream>

#include "core/elastic.h"
#include "core/errors.h"

namespace granlab::continuum {

PlaneElasticity isotropic(double E, double nu, double rho, Plane plane) {
  PlaneElasticity m;
  m.rho_kg_m3 = rho;
  m.C = plane == Plane::kStrain ? elastic::plane_strain_stiffness(E, nu) : elastic::plane_stress_stiffness(E, nu);
  std::ostringstream s;
  s << "isotropic E=" << E << " Pa nu=" << nu << (plane == Plane::kStrain ? " plane strain" : " plane stress");
  m.description = s.str();
  return m;
}

PlaneElasticity orthotropic(double C11, double C22, double C12, double C66, double rho) {
  PlaneElasticity m;
  m.rho_kg_m3 = rho;
  m.C = elastic::orthotropic_stiffness(C11, C22, C12, C66);
  std::ostringstream s;
  s << "orthotropic C11=" << C11 << " C22=" << C22 << " C12=" << C12 << " C66=" << C66 << " Pa";
  m.description = s.str();
  return m;
}

void check_material(const Law& law, const std::string& source) {
  auto need = [&source](bool given, const std::string& key, const std::string& allowed) {
    if (!given) throw InputError(source + ": key '" + key + "': missing; the continuum needs it (" + allowed + ")");
  };
  need(law.rho_bulk_kg_m3.has_value(), "rho_bulk_kg_m3", "> 0");
  if (law.orthotropic()) {
    need(law.C11_Pa.has_value(), "C_Pa.C11", "> 0");
    need(law.C22_Pa.has_value(), "C_Pa.C22", "> 0");
    need(law.C12_Pa.has_value(), "C_Pa.C12", "C12^2 < C11 C22");
    need(law.C66_Pa.has_value(), "C_Pa.C66", "> 0");
    return;
  }
  need(law.E_Pa.has_value(), "E_Pa", "> 0; or give C_Pa {C11, C22, C12, C66}");
  need(law.nu.has_value(), "nu", "-1 < nu < 0.5");
}

PlaneElasticity material(const Law& law, Plane plane) {
  check_material(law, "law");
  const double rho = law.rho_bulk_kg_m3->value;
  if (law.orthotropic())
    return orthotropic(law.C11_Pa->value, law.C22_Pa->value, law.C12_Pa->value, law.C66_Pa->value, rho);
  return isotropic(law.E_Pa->value, law.nu->value, rho, plane);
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
