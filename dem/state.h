// The state of a bonded-particle sample: particles and bonds as structures of arrays.
// Everything is per unit thickness (docs/physics.md section 1): masses in kg/m, stiffnesses in
// N/m per m, moments of inertia in kg m.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace granlab::dem {

struct Particles {
  std::vector<double> x, y;      // position (m)
  std::vector<double> vx, vy;    // velocity (m/s)
  std::vector<double> phi, w;    // rotation (rad, counter-clockwise) and its rate (rad/s)
  std::vector<double> fx, fy;    // force (N/m)
  std::vector<double> t;         // torque (N m / m)
  std::vector<double> r;         // radius (m)
  std::vector<double> m, I;      // mass rho pi r^2, moment of inertia m r^2 / 2
  std::vector<double> inv_m, inv_I;  // 0 for kinematic particles (driven or fixed)
  std::vector<std::int32_t> group;   // index into the scene's groups, -1 for none

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Appends a free particle at rest.
  void add(double px, double py, double radius, double density_kg_m3);
};

// A bond's geometry is fixed when it is made (d0, theta0, half-width b, initial crack c0, each
// bond's own when the scene draws them: dem/bond_geometry.h); its crack half-width c only
// grows, and the stiffnesses follow c (docs/physics.md sections 2 and 4).
struct Bonds {
  std::vector<std::int32_t> i, j;
  std::vector<double> d0;        // centre distance at bonding (m)
  std::vector<double> theta0;    // bond-line angle at bonding (rad)
  std::vector<double> theta;     // current bond-line angle, unwrapped (rad)
  std::vector<double> ux, uy;    // bond-line direction at the last force evaluation
  std::vector<double> b, c;      // bond half-width and crack half-width (m)
  std::vector<double> c0;        // crack half-width at bonding (m): the drawn initial crack
  std::vector<double> kn, ks, kr;  // tension, shearing-torsion, rolling-torsion stiffness
  std::vector<std::uint8_t> broken;

  std::size_t size() const { return i.size(); }
  std::size_t count_intact() const;
};

}  // namespace granlab::dem
