// The exact estimate's static solve (docs/physics.md section 10.3): K x = 0 on the free dofs,
// x = u on the prescribed ones, for several prescribed fields at once,
//
//     K_ff x_f = -K_fp u_p,
//
// with one CHOLMOD factor of K_ff (core/cholmod_util.h) and one solve per column. The static
// path's factor (dem/static_factor.h) is not used: its Dirichlet data are one rigid
// displacement of a driven group per load, and here every boundary particle has its own
// affine displacement, three fields on one factor.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace granlab::network {

struct DirichletSolution {
  Eigen::MatrixXd x;    // every dof; u on the prescribed dofs
  double residual = 0;  // max over columns of |K_ff x_f - f| / |f| (0 when f = 0)
};

// free_dof[d] != 0 for the dofs solved for. ResultError when K_ff is not positive definite
// (a loose cluster) or the solution is not finite.
DirichletSolution solve_dirichlet(const Eigen::SparseMatrix<double>& K, const std::vector<std::uint8_t>& free_dof,
                                  const Eigen::MatrixXd& u);

}  // namespace granlab::network
