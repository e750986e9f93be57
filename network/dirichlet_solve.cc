#include "network/dirichlet_solve.h"

#include <cmath>
#include <string>

#include "core/cholmod_util.h"
#include "core/errors.h"

namespace granlab::network {

namespace {

// Singular when CHOLMOD's reciprocal condition estimate (the pivots' ratio) is at round-off,
// as on the DEM's static path and the continuum's static solves.
constexpr double kSingularRcond = 1e-12;

struct FreeSystem {
  std::vector<cholmod::Index> colp, rowi;
  std::vector<double> vals;
  Eigen::MatrixXd rhs;  // -K_fp u_p, one column per field
};

// The upper triangle of K_ff in compressed columns, and the right-hand sides.
FreeSystem free_system(const Eigen::SparseMatrix<double>& K, const std::vector<int>& index, int nf,
                       const Eigen::MatrixXd& u) {
  FreeSystem s;
  s.rhs = Eigen::MatrixXd::Zero(nf, u.cols());
  s.colp.reserve(std::size_t(nf) + 1);
  for (int col = 0; col < K.outerSize(); ++col) {
    const int j = index[std::size_t(col)];
    if (j >= 0) s.colp.push_back(cholmod::Index(s.vals.size()));
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int i = index[std::size_t(it.row())];
      if (i >= 0 && j >= 0 && i <= j) s.rowi.push_back(i), s.vals.push_back(it.value());
      else if (i >= 0 && j < 0) s.rhs.row(i) -= it.value() * u.row(col);
    }
  }
  s.colp.push_back(cholmod::Index(s.vals.size()));
  return s;
}

}  // namespace

DirichletSolution solve_dirichlet(const Eigen::SparseMatrix<double>& K, const std::vector<std::uint8_t>& free_dof,
                                  const Eigen::MatrixXd& u) {
  const int n = int(K.rows());
  std::vector<int> index(std::size_t(n), -1);
  int nf = 0;
  for (int d = 0; d < n; ++d)
    if (free_dof[std::size_t(d)]) index[std::size_t(d)] = nf++;
  DirichletSolution out{u, 0.0};
  if (nf == 0) return out;
  FreeSystem s = free_system(K, index, nf, u);
  cholmod::Common cm;
  cholmod_sparse A = cholmod::upper_triangle(std::size_t(nf), s.colp, s.rowi, s.vals.data());
  cholmod_factor* L = cholmod_l_analyze(&A, &cm.c);
  cm.check(L != nullptr, "analysis");
  {
    const cholmod::SerialRegions serial;
    cholmod_l_factorize(&A, L, &cm.c);
  }
  if (L->minor < L->n || !(cholmod_l_rcond(L, &cm.c) > kSingularRcond)) {
    cholmod_l_free_factor(&L, &cm.c);
    throw ResultError("network model: the stiffness of the window's free particles is singular (a cluster that "
                      "no bond ties to the boundary layer and that was not recognised as floating)");
  }
  cholmod_dense B{};
  B.nrow = B.d = std::size_t(nf);
  B.ncol = std::size_t(u.cols());
  B.nzmax = B.nrow * B.ncol;
  B.x = s.rhs.data();  // column major, leading dimension nf
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* X = cholmod_l_solve(CHOLMOD_A, L, &B, &cm.c);
  cm.check(X != nullptr, "solve");
  const Eigen::Map<const Eigen::MatrixXd> x(static_cast<const double*>(X->x), nf, u.cols());
  // The residual from K_ff itself (both triangles), column by column.
  Eigen::MatrixXd r = -s.rhs;
  for (int j = 0; j < nf; ++j)
    for (cholmod::Index q = s.colp[std::size_t(j)]; q < s.colp[std::size_t(j) + 1]; ++q) {
      const int i = int(s.rowi[std::size_t(q)]);
      const double v = s.vals[std::size_t(q)];
      r.row(i) += v * x.row(j);
      if (i != j) r.row(j) += v * x.row(i);
    }
  for (int c = 0; c < u.cols(); ++c) {
    const double f = s.rhs.col(c).norm();
    if (f > 0) out.residual = std::max(out.residual, r.col(c).norm() / f);
  }
  for (int d = 0; d < n; ++d)
    if (index[std::size_t(d)] >= 0) out.x.row(d) = x.row(index[std::size_t(d)]);
  cholmod_l_free_dense(&X, &cm.c);
  cholmod_l_free_factor(&L, &cm.c);
  if (!out.x.allFinite() || !std::isfinite(out.residual))
    throw ResultError("network model: the exact solve gave a non-finite field (residual " +
                      std::to_string(out.residual) + ")");
  return out;
}

}  // namespace granlab::network
