// Plane stiffness of a regular square lattice (the Griffith sample of the paper): an
// orthotropic solid with axes along the lattice, described by C11, C22, C12, C66
// (sigma_xx = C11 eps_xx + C12 eps_yy, sigma_yy = C12 eps_xx + C22 eps_yy,
//  sigma_xy = C66 gamma_xy, gamma_xy = 2 eps_xy), per unit thickness, in Pa.
//
// The fit (lattice_speed_residual.h, lateral_stress_residual.h):
//   - C11, C22, C66 from measured long-wave speeds, c_l along x, c_l along y and c_s, each row
//     with its own bulk density. Each modulus sees only its own speed column, so its standard
//     error comes from that column's spread alone: weights are the column's sample standard
//     deviation (2 or more rows with scatter), otherwise the default relative uncertainty
//     (1 %), said in the diagnostics. No chi^2 rescaling.
//   - C12 only from quasi-static uniaxial-strain tests (sigma_xx = C12 eps_yy), uniform weights,
//     covariance scaled by the reduced chi^2 (one test: C12 without a standard error). Without
//     such tests C12 is absent: wave speeds along the axes do not contain it, and a
//     nearest-neighbour square lattice has C12 = 0 only at long wavelength.
//
// CSV (read_lattice_csv), header row, any column order:
//     c_lx_m_s, c_ly_m_s, c_s_m_s, rho_bulk_kg_m3   required, c_lx, c_ly > 0, c_s >= 0
//     strain_yy, stress_xx_Pa                      optional pair; a row's cells may be empty
//                                                  (no quasi-static test for that row)
//     seed                                         optional, recorded in the provenance
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "calibrate/estimate.h"

namespace granlab::calibrate {

struct LatticeMeasurement {
  double c_lx_m_s = 0.0;
  double c_ly_m_s = 0.0;
  double c_s_m_s = 0.0;
  double rho_bulk_kg_m3 = 0.0;
  std::optional<double> strain_yy;     // uniaxial-strain test: imposed eps_yy (eps_xx = 0)
  std::optional<double> stress_xx_Pa;  // and the lateral stress it produced
};

struct LatticeData {
  std::string path;
  std::vector<LatticeMeasurement> rows;
  std::vector<long long> seeds;
  std::vector<std::string> ignored_columns;
};

LatticeData read_lattice_csv(const std::string& path);

struct LatticeOptions {
  double default_relative_sigma = 0.01;
};

struct LatticeFit {
  int n_rows = 0;
  int n_static_tests = 0;
  std::optional<Estimate> C11_Pa, C22_Pa, C12_Pa, C66_Pa;
  Estimate rho_bulk_kg_m3;
  FitSummary summary;  // of the speed fit; the C12 fit's diagnostics are appended
};

LatticeFit fit_lattice(const std::vector<LatticeMeasurement>& rows, const LatticeOptions& options = {});

// A square lattice of equal disks, spacing s (centre distance at bonding), radius R, each
// nearest-neighbour pair bonded with the stiffnesses of docs/physics.md section 2 (per unit
// thickness): k_n (N/m per m, i.e. Pa), k_s (Pa), k_r (N m per rad per m, i.e. N).
struct SquareLattice {
  double spacing_m = 0.0;
  double radius_m = 0.0;
  double k_n_Pa = 0.0;
  double k_s_Pa = 0.0;
  double k_r_N = 0.0;
};

struct PlaneStiffness {
  double C11_Pa = 0.0, C22_Pa = 0.0, C12_Pa = 0.0, C66_Pa = 0.0;
};

// Long-wave (homogenised) stiffness of the square lattice, rotations relaxed:
//
//   C11 = C22 = k_n,   C12 = 0,   C66 = k_s (2R)^2 / (2 s^2)   (= k_s / 2 for touching disks)
//
// Derivation (one particle, one x-bond and one y-bond per cell of area s^2):
//   - Uniaxial strain eps_xx: each x-bond stretches by u_n = eps_xx s and carries k_n eps_xx s;
//     one x-bond crosses each length s of a cut x = const, so sigma_xx = k_n eps_xx, C11 = k_n.
//     The y-bonds neither stretch nor turn: sigma_yy = 0, so C12 = 0.
//   - Pure shear eps_xy = gamma/2 with a uniform particle rotation phi: the x-bond line turns
//     by +gamma/2, the y-bond line by -gamma/2, so (docs/physics.md section 3, R_i + R_j = 2R)
//     u_s = 2R (gamma/2 - phi) and u_s = 2R (-gamma/2 - phi). The cell energy
//     U = k_s/2 (2R)^2 [(gamma/2 - phi)^2 + (gamma/2 + phi)^2] is least at phi = 0 (rotations
//     relaxed; simple shear gives the same with phi = -gamma/2, the material rotation).
//     U / s^2 = C66 gamma^2 / 2 gives C66 = k_s (2R)^2 / (2 s^2).
//   - k_r does not enter: a long wave turns neighbours alike (dpsi = 0); rolling stiffness
//     sets the rotational (optical) branch and the dispersion at shorter wavelength.
PlaneStiffness square_lattice_long_wave(const SquareLattice& lattice);

// Long-wave stiffness of the hexagonal (triangular) lattice of the same disks, spacing and
// bonds (three bond directions 60 degrees apart, cell area sqrt(3)/2 s^2), isotropic:
//
//   C11 = C22 = sqrt(3)/4 (3 k_n + k_s'),   C12 = sqrt(3)/4 (k_n - k_s'),
//   C66 = (C11 - C12) / 2 = sqrt(3)/4 (k_n + k_s'),   k_s' = k_s (2R)^2 / s^2
//
// Derivation (docs/physics.md section 10.2): every disk is a centre of inversion and the
// three bond directions' shear modes cancel at each disk, so the affine field u = eps x with
// no rotation is in equilibrium and C = (1/A_cell) sum over the three directions of
// (k_n s^2 a a^T + k_s (2R)^2 s s^T), a = (nx^2, ny^2, nx ny), s = (-nx ny, nx ny, (nx^2 - ny^2)/2).
PlaneStiffness hexagonal_lattice_long_wave(const SquareLattice& lattice);

// Bulk (area) density of the square lattice of disks of material density rho: rho pi R^2 / s^2.
double square_lattice_density(const SquareLattice& lattice, double rho_particle_kg_m3);

}  // namespace granlab::calibrate
