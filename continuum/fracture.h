// Static linear elasticity and crack-tip stress intensity: the J-integral in its equivalent
// domain form and displacement correlation as a cross-check.
#pragma once
#include <utility>
#include <vector>

#include "continuum/elastic_operator.h"

namespace granlab::continuum {

// K u = f_ext with u_d = value on the prescribed dofs. Solved on the free partition,
//   K_FF u_F = f_F - K_FP u_P,
// with CHOLMOD's supernodal Cholesky (core/cholmod_util.h). InputError if K_FF is singular
// (rigid motion not restrained: the pivots' ratio at round-off).
Vec solve_static(const ElasticOperator& elastic, const std::vector<std::pair<int, double>>& prescribed,
                 const Vec& f_ext);

// Consistent nodal forces of a uniform traction t (Pa) on a boundary polyline through `nodes`
// (in order along it): each segment of length l gives t l / 2 to each of its two end nodes.
void add_edge_traction(const Mesh& mesh, const std::vector<int>& nodes, const Eigen::Vector2d& traction_Pa,
                       Vec& f_ext);

// Equivalent domain integral (Shih, Moran & Nakamura 1986), no crack-face traction or body force:
//   J = sum_e A_e (sigma_ij du_i/dx_1 - W delta_1j) dq/dx_j,   W = 1/2 sigma : eps,
// x_1 along `direction` (the way the crack would extend). q = 1 within Chebyshev distance
// r_in_m of the tip, 0 beyond r_out_m, linear between, interpolated by the element shape
// functions; only the ring of elements where q varies contributes.
struct CrackTip {
  Eigen::Vector2d x;
  Eigen::Vector2d direction;  // unit vector
};
double j_integral(const Mesh& mesh, const ElasticOperator& elastic, const Vec& u, const CrackTip& tip,
                  double r_in_m, double r_out_m);

// K_I = sqrt(J E'), E' from crack_modulus_x (E/(1-nu^2) isotropic plane strain).
double k_from_j(double J, double E_prime_Pa);

// Displacement correlation. Near the tip the crack opens as (Williams; any plane material with
// the crack on a symmetry axis, E' as above)
//   delta(r) = u_y(upper) - u_y(lower) = 8 K_I / E' sqrt(r / (2 pi)),
// so K_app(r) = E' delta / 8 sqrt(2 pi / r). The Griffith profile of a centre crack,
// delta = 4 sigma / E' sqrt(r (2a - r)), makes delta^2 / r exactly linear in r, so K_I comes from
// a least-squares line delta^2 / r = A + B r over the face node pairs with r_min <= r <= r_max:
//   K_I = E' / 8 sqrt(2 pi A).
// Linear triangles under-represent the sqrt(r) field within a few elements of the tip (measured
// on the union-jack mesh: K_app ~ K (1 - 0.2 h / r)), so r_min should be several elements.
struct DisplacementCorrelation {
  double K_Pa_sqrt_m = 0.0;
  std::vector<double> r_m, K_apparent;
};
DisplacementCorrelation displacement_correlation(const Mesh& mesh, const std::vector<int>& lower,
                                                 const std::vector<int>& upper, const Vec& u,
                                                 const Eigen::Vector2d& tip, double E_prime_Pa,
                                                 double r_min_m, double r_max_m);

// The opening stress sigma_yy at a point: CST stresses are constant per element, so the mean
// over the elements whose closure holds the point (two on an element edge, more at a node).
// Throws InputError when no element holds it. The point-stress (tip-bond) criterion reads it
// at a distance r ahead of a crack tip (calibrate/griffith.h, point_stress).
double opening_stress_at(const Mesh& mesh, const ElasticOperator& op, const Vec& u, const Eigen::Vector2d& point);

}  // namespace granlab::continuum
