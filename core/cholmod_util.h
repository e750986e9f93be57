// What granlab's sparse Cholesky factorisations (the DEM's static path, dem/static/static_factor.h,
// the continuum's static solves, continuum/fracture.h, the network model's exact estimate,
// network/effective_elastic.h) need around CHOLMOD: its workspace with the settings granlab
// uses, OpenMP and BLAS kept from oversubscribing the cores, low-rank modifications given as
// plain columns, and the one Dirichlet solve.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cholmod.h>

namespace granlab::cholmod {

using Index = SuiteSparse_long;

// A cholmod_common started and finished with its owner: supernodal factorisations, BLAS on
// the calling thread (see single_threaded_blas in the .cc).
struct Common {
  cholmod_common c;
  Common();
  ~Common();
  Common(const Common&) = delete;
  Common& operator=(const Common&) = delete;
  // Throws std::runtime_error naming `what` when a call failed or ran out of memory.
  void check(bool ok, const char* what) const;
};

// CHOLMOD's supernodal factorisation opens OpenMP regions of a fixed four threads around its
// large supernodes; on two cores their spinning took 87 % of a factorisation's time. Inside
// one of granlab's parallel regions they are nested and run serially anyway; outside, this
// makes them inactive for its lifetime.
class SerialRegions {
 public:
  SerialRegions();
  ~SerialRegions();
  SerialRegions(const SerialRegions&) = delete;
  SerialRegions& operator=(const SerialRegions&) = delete;

 private:
  int saved_ = -1;
};

// A view of a symmetric matrix held as its upper triangle in compressed columns (n + 1
// column starts p, sorted row indices i, values x), as CHOLMOD's own matrix type.
cholmod_sparse upper_triangle(std::size_t n, const std::vector<Index>& p, const std::vector<Index>& i, double* x);

// One column of a modification C: (row of the factor's permuted order, value).
using Column = std::vector<std::pair<Index, double>>;

// L D L^T +- C C^T in place (update when `update`, downdate otherwise); the columns' rows are
// sorted here. L becomes simplicial LDL^T if it was not.
void modify(bool update, std::vector<Column>& columns, cholmod_factor* L, Common& cm);

// K u = f with the dofs whose free_index is -1 held at u's values (Dirichlet),
//     K_ff x = f_f - K_fp u_p,
// for every column of u and f at once, on one supernodal factor of K_ff. K is column-major with
// sorted rows; free_index numbers the free dofs 0 .. nf - 1 in order. On return u's free rows
// hold x. false, u unchanged, when K_ff is singular (pivot ratio at or below 1e-12, the DEM
// static path's criterion). `residual`, when given, gets max over the columns of
// |K_ff x - rhs| / |rhs| (0 for a zero right-hand side).
bool solve_dirichlet(const Eigen::SparseMatrix<double>& K, const std::vector<int>& free_index, int nf,
                     const Eigen::MatrixXd& f, Eigen::MatrixXd& u, double* residual = nullptr);

}  // namespace granlab::cholmod
