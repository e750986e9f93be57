// The linear elastic operator on a CST mesh: internal forces f = -K u computed element by
// element (no global matrix on the explicit path), lumped masses, the stable-step bound.
//
// Element choice: linear 3-node triangles (constant strain). They reproduce constant strain
// exactly (the patch test), have no zero-energy (hourglass) modes, so no stabilisation
// parameter to tune, and their element eigenvalue bound is cheap and closed. Q4 with one-point
// integration would be cheaper per area but needs hourglass control whose stiffness would
// enter the wave speeds we are trying to verify.
#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "continuum/element_kernel.h"
#include "continuum/material.h"
#include "continuum/mesh.h"

namespace granlab::continuum {

using Vec = Eigen::VectorXd;

// Strain-displacement of a CST with nodes 1..3 (cyclic i, j, k):
//   b_i = y_j - y_k,  c_i = x_k - x_j,  A = area
//   eps = B u_e,  B = 1/(2A) [[b1, 0, b2, 0, b3, 0], [0, c1, 0, c2, 0, c3], [c1, b1, c2, b2, c3, b3]]
struct Element {
  std::array<int, 3> node;
  double area_m2;
  std::array<double, 3> b, c;  // already divided by 2A: B's entries
};

class ElasticOperator {
 public:
  ElasticOperator(const Mesh& mesh, const PlaneElasticity& material);

  int num_dofs() const { return static_cast<int>(mass_.size()); }
  const std::vector<Element>& elements() const { return elements_; }
  const PlaneElasticity& material() const { return material_; }

  // f = -K u = -sum_e A_e B_e^T C B_e u_e  (per unit thickness). f is overwritten.
  // Elements are visited colour by colour (no two elements of a colour share a node), so the
  // OpenMP scatter within a colour has no races and every dof sums its contributions in the
  // same order (one per colour, colours in sequence) whatever the thread count: the result is
  // bit-identical for 1, 2, ... threads. Allocates nothing when f already has the right size.
  void internal_force(const Vec& u, Vec& f) const;
  int num_colours() const { return by_colour_.num_colours(); }
  const ElementArrays& coloured_elements() const { return by_colour_; }  // the kernel's arrays
  // U = 1/2 u^T K u = sum_e 1/2 A_e eps_e^T C eps_e
  double strain_energy(const Vec& u) const;
  // Lumped (row-sum) mass per dof: each node gets rho A_e / 3 from every element it touches.
  const Vec& lumped_mass() const { return mass_; }

  Eigen::Vector3d strain(int e, const Vec& u) const;  // (e_xx, e_yy, gamma_xy)
  Eigen::Vector3d stress(int e, const Vec& u) const { return material_.C * strain(e, u); }
  Eigen::Matrix<double, 6, 6> element_stiffness(int e) const;  // K_e = A B^T C B
  Eigen::SparseMatrix<double> stiffness() const;              // assembled K (static path)

  // Upper bound on omega_max of the assembled M^-1 K (Irons' element eigenvalue theorem: the
  // global maximum never exceeds the largest element maximum with the lumped element mass).
  double omega_max_element_bound() const;
  // Power iteration on M^-1 K: approaches omega_max from below (the unsafe side); a diagnostic.
  double omega_max_power(int iterations = 200) const;
  // Central differences are stable for dt < 2 / omega_max; this uses the element bound (safe).
  double stable_step() const { return 2.0 / omega_max_element_bound(); }

 private:
  void colour_elements(int num_nodes);

  PlaneElasticity material_;
  std::vector<Element> elements_;
  ElementArrays by_colour_;          // elements_ regrouped by colour, flat (the kernel's order)
  Vec mass_;
};

}  // namespace granlab::continuum
