// Plane linear elasticity per unit thickness: sigma = C eps with Voigt vectors
// sigma = (s_xx, s_yy, s_xy), eps = (e_xx, e_yy, gamma_xy = 2 e_xy).
#pragma once
#include <Eigen/Dense>
#include <string>

#include "core/law.h"

namespace granlab::continuum {

enum class Plane { kStrain, kStress };

struct PlaneElasticity {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();  // plane stiffness, Pa (N/m per m thickness)
  double rho_kg_m3 = 0.0;                       // area-based bulk density (docs/physics.md section 1)
  std::string description;
};

// Isotropic E, nu (3D constants), reduced to the plane (core/elastic.h):
//   plane strain: C = E/((1+nu)(1-2nu)) [[1-nu, nu, 0], [nu, 1-nu, 0], [0, 0, (1-2nu)/2]]
//   plane stress: C = E/(1-nu^2)        [[1, nu, 0], [nu, 1, 0], [0, 0, (1-nu)/2]]
PlaneElasticity isotropic(double E_Pa, double nu, double rho_kg_m3, Plane plane);

// Orthotropic material given directly by its plane stiffness (axes x, y):
//   C = [[C11, C12, 0], [C12, C22, 0], [0, 0, C66]]. Already a 2D law: no plane reduction.
PlaneElasticity orthotropic(double C11, double C22, double C12, double C66, double rho_kg_m3);

// The continuum's material of a law file's law: the orthotropic stiffness when the law gives
// C_Pa (already a 2D law: `plane` is ignored), else the isotropic E, nu reduced to `plane`.
// What the continuum needs of a law is checked first (check_material, naming the source "law").
PlaneElasticity material(const Law& law, Plane plane);

// What the continuum needs of a law: rho_bulk_kg_m3, and E_Pa with nu or all four of C_Pa.
// Throws InputError naming `source`, the missing key and what is allowed.
void check_material(const Law& law, const std::string& source);

// Plane-wave speeds along x and y: P waves sqrt(C11/rho), sqrt(C22/rho); S waves sqrt(C66/rho).
double p_speed_x(const PlaneElasticity& m);
double p_speed_y(const PlaneElasticity& m);
double s_speed(const PlaneElasticity& m);

// Effective modulus E' in G = J = K_I^2 / E' for a crack along x opening in y, from the
// plane compliance a = C^-1 (Sih, Paris & Irwin 1965, rectilinear anisotropy with the crack
// on a symmetry axis; exact for that case):
//   1/E' = sqrt(a11 a22 / 2) * sqrt( sqrt(a22/a11) + (2 a12 + a66) / (2 a11) )
// Isotropic: E' = E/(1-nu^2) in plane strain, E in plane stress.
double crack_modulus_x(const PlaneElasticity& m);

}  // namespace granlab::continuum
