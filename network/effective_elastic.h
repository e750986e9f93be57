// The analytic elastic model of a bond network (docs/physics.md section 10): from the bonds
// alone, the plane stiffness C of a rectangular window of the sample, per unit thickness,
//
//     sigma = C e,   e = (eps_xx, eps_yy, gamma_xy),   sigma = (sigma_xx, sigma_yy, sigma_xy),
//
// by three estimates on the same window, bond set and area, so that their ratios mean
// something:
//
//   affine   every particle displaced u = eps x, no rotation (Voigt):  C_aff = U^T K U / A;
//   Ritz     the affine field plus the three one-step relaxation fields D (each free particle
//            relaxed with its neighbours held, delta_i = -K_ii^-1 (K U)_i) as a Rayleigh-Ritz
//            basis:  C_RR = C_aff - (U^T K D) (D^T K D)^+ (D^T K U) / A;
//   exact    the boundary layer held on the affine field, every other particle of the window
//            in equilibrium (CHOLMOD):  C_ex = X^T K X / A.
//
// K is the project's assembled bond stiffness (dem/linear_stiffness.h), each bond's block
// weighted by the fraction of its branch segment inside the window's cells (the power cells
// of the particles whose centre is in the window's rectangle, network/power_cells.h), and A
// is those cells' area: on a regular lattice every such cell is a unit cell and C is the
// lattice's, whatever the rectangle, once it is clear of the sample's surface. U, D, X hold
// one field per strain mode (columns), 3 dofs (x, y, phi) per particle. Every field is
// kinematically admissible for the same boundary, so C_aff >= C_RR >= C_ex (positive
// semidefinite order).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "dem/porosity.h"
#include "dem/state.h"

namespace granlab::network {

// What a window does with the particles of the sample's surface whose centre is in its
// rectangle: their power cells are not closed by neighbours but by the box (docs/physics.md
// section 10.1).
//   kLeaveOut   they are not the window's (the bulk: a cell the box closes is the box's
//               choice, not the material's); the window's region is the cells the network
//               closes;
//   kCloseByBox they own their cells closed by the box (the whole sample as a body, surface
//               included: A is then the box, and every bond counts whole).
enum class SurfaceCells { kLeaveOut, kCloseByBox };

// Who is where in a window (docs/physics.md section 10.1). The rectangle only picks the
// particles; the window's region is their own cells (network/power_cells.h):
//   inside    centre in the rectangle (closed), and a cell the network closes unless
//             SurfaceCells::kCloseByBox: these particles own their power cells;
//   area_m2   A, the area of the inside particles' cells (each clipped to the sample's box);
//   boundary  inside, and bonded (intact bond) to a particle outside, or with a bond only in
//             part inside the cells, or centre within one own diameter of the rectangle's
//             edge: prescribed the affine field;
//   free      inside and not boundary; floating: free, but in a cluster of free particles
//             with no bond to a prescribed one (it carries no load and stays at u = 0 in the
//             exact field);
//   weight    per bond: the fraction of its branch segment (centre to centre) inside the
//             inside particles' cells, 0 for a broken bond.
struct WindowNetwork {
  dem::Window window;         // the rectangle that picks the particles
  dem::Window box;            // the sample's extent, which closes the cells of its surface
  double area_m2 = 0;         // A: the inside particles' cells
  double window_area_m2 = 0;  // the rectangle's area (it only picks the particles)
  double solid_area_m2 = 0;   // sum pi r^2 over the inside particles
  std::vector<std::uint8_t> inside, free, floating;
  std::vector<double> weight;
  std::vector<double> cell_area_m2;  // per inside particle, 0 for the others
  std::size_t n_inside = 0, n_boundary = 0, n_free = 0, n_floating = 0;
  std::size_t n_on_box = 0;        // centres in the rectangle whose cell the box closes
  std::size_t n_bonds_inside = 0;  // intact bonds with both ends inside
  double weighted_bonds = 0;       // sum of the weights
  double coordination = 0;         // 2 weighted_bonds / n_inside
};

// The disks' bounding box [min(x - r), max(x + r)] x [min(y - r), max(y + r)]: the box of a
// lattice sample; a deposit's is its walls, floor and highest top (network::sample_window's
// "full").
dem::Window disks_extent(const dem::Particles& p);

// box: the sample's extent, which closes the cells of its surface particles.
WindowNetwork window_network(const dem::Particles& p, const dem::Bonds& b, const dem::Window& w,
                             const dem::Window& box, SurfaceCells surface = SurfaceCells::kLeaveOut);

// Fraction of the segment (ax, ay) -> (bx, by) inside the rectangle (Liang-Barsky clipping):
// the bonds' weights when the rectangle was the window's region; the cells' weights are
// network::bond_fractions_in_cells.
double segment_fraction_in_window(double ax, double ay, double bx, double by, const dem::Window& w);

// K over all 3 n dofs, bond k's block (dem::linear_bond_block) times weight[k].
Eigen::SparseMatrix<double> weighted_stiffness(const dem::Particles& p, const dem::Bonds& b,
                                               const std::vector<double>& weight);

// The three unit strain modes' affine fields (3 n x 3), positions measured from the window's
// centre: mode 0 eps_xx = 1, mode 1 eps_yy = 1, mode 2 gamma_xy = 1; no rotation.
Eigen::MatrixXd affine_fields(const dem::Particles& p, const dem::Window& w);

// The affine estimate as a sum over the bonds (docs/physics.md section 10.2):
//     C_aff = (1/A) sum_k w_k (K_n L^2 a a^T + K_s Rs^2 s s^T),
// a = (nx^2, ny^2, nx ny), s = (-nx ny, nx ny, (nx^2 - ny^2)/2), L the branch length, Rs = R_i + R_j.
Eigen::Matrix3d affine_closed_form(const dem::Particles& p, const dem::Bonds& b, const std::vector<double>& weight,
                                   double area_m2);

// The Love-Weber mean stress of each field (column a of the result: the Voigt stress of field
// column a),  sigma = (1/A) sum_k w_k f_k (x) l_k,  f_k the linear force particle j exerts on
// bond k (minus the bond's force on j: tension positive), l_k = x_j - x_i; the shear
// component is the mean of sigma_xy and sigma_yx.
Eigen::Matrix3d love_weber_stress(const dem::Particles& p, const dem::Bonds& b, const std::vector<double>& weight,
                                  double area_m2, const Eigen::MatrixXd& fields);

struct ElasticEstimates {
  WindowNetwork net;
  Eigen::Matrix3d affine, local, ritz, exact;  // Pa; local: the relaxation step at unit weight
  Eigen::MatrixXd affine_fields, relaxation_fields, exact_fields;  // 3 n x 3
  std::size_t ritz_rank = 0;  // independent relaxation directions kept (0 when none is needed)
  double exact_residual = 0;  // |K_ff x - f| / |f| of the exact solve
};

// The three estimates on window w of the sample whose extent is box. ResultError when the
// window holds no particle, no bond or no free particle, when K over the free particles is
// singular, or when a result is not finite.
ElasticEstimates effective_elastic(const dem::Particles& p, const dem::Bonds& b, const dem::Window& w,
                                   const dem::Window& box, SurfaceCells surface = SurfaceCells::kLeaveOut);
// The same with box = disks_extent(p), surface cells left out.
ElasticEstimates effective_elastic(const dem::Particles& p, const dem::Bonds& b, const dem::Window& w);

// Uniaxial-stress constants of a plane stiffness (S = C^-1): E_x = 1/S11, E_y = 1/S22,
// nu_xy = -S12/S11 (contraction along y under a stress along x), nu_yx = -S12/S22.
struct UniaxialModuli {
  double E_x_Pa = 0, E_y_Pa = 0, nu_xy = 0, nu_yx = 0;
};
UniaxialModuli uniaxial_moduli(const Eigen::Matrix3d& C);

}  // namespace granlab::network
