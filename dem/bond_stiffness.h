// Bond stiffness from the strip model (docs/physics.md section 2; the paper's Eq. 1).
//
// The bond fills the space between two disks for lateral offsets c <= |y| <= b from the
// line of centres; each strip dy is an elastic column of length
//     L(y) = d0 - sqrt(Ri^2 - y^2) - sqrt(Rj^2 - y^2).
// The three deformation modes have the stiffnesses (per unit thickness)
//     K_n = E_b Int dy / L,   K_s = G_b Int dy / L,   K_r = E_b Int y^2 dy / L.
#pragma once

namespace granlab::dem {

struct BondGeometry {
  double Ri = 0, Rj = 0;  // radii (m)
  double d0 = 0;          // centre distance at bonding (m)
  double b = 0;           // bond half-width (m)
  double c = 0;           // crack half-width (m), 0 <= c < b
};

struct BondStiffness {
  double kn = 0, ks = 0, kr = 0;  // N/m per m, N/m per m, N m per rad per m
};

// Strip length L(y) of the bond at lateral offset y.
double strip_length(const BondGeometry& g, double y);

// Int_{c<=|y|<=b} dy / L(y) and Int y^2 dy / L(y): closed form when Ri == Rj, GSL adaptive
// quadrature otherwise.
struct StripIntegrals {
  double inv_length = 0;     // Int dy / L (dimensionless)
  double y2_inv_length = 0;  // Int y^2 dy / L (m^2)
};
StripIntegrals strip_integrals(const BondGeometry& g);
StripIntegrals strip_integrals_closed_form(const BondGeometry& g);  // requires Ri == Rj
StripIntegrals strip_integrals_quadrature(const BondGeometry& g);   // any radii

BondStiffness bond_stiffness(const BondGeometry& g, double E_b, double nu_b);

// The paper's closed forms for equal radii, a = d0 / 2R, theta = asin(y / R):
//   Phi(theta) = -theta + a / sqrt(a^2-1) acos((a cos theta - 1) / (a - cos theta))
//   Psi(theta) = theta/2 + sin(2 theta)/4 + a sin theta + (a^2-1) theta
//                - a sqrt(a^2-1) acos((a cos theta - 1) / (a - cos theta))
// so that K_n / E_b = [Phi]_{theta_c}^{theta_b} and K_r / (E_b R^2) = [Psi]_{theta_c}^{theta_b}.
double paper_phi(double a, double theta);
double paper_psi(double a, double theta);

}  // namespace granlab::dem
