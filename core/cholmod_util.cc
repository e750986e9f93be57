#include "core/cholmod_util.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>

#include <dlfcn.h>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace granlab::cholmod {

namespace {

// When the system BLAS is OpenBLAS, its threads spin and yield around every small supernode
// of the factor (a third of a factorisation's time on the 2-core machine). granlab runs
// independent solves on its own threads instead, so BLAS stays on the calling thread.
void single_threaded_blas() {
  static std::once_flag once;
  std::call_once(once, [] {
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
  });
}

}  // namespace

Common::Common() {
  single_threaded_blas();
  cholmod_l_start(&c);
  c.supernodal = CHOLMOD_SUPERNODAL;
  // CHOLMOD prints its warnings (a matrix not positive definite) on stdout, where --json
  // output goes; the status codes say the same and are checked instead.
  c.print = 0;
}

Common::~Common() { cholmod_l_finish(&c); }

void Common::check(bool ok, const char* what) const {
  if (!ok || c.status == CHOLMOD_OUT_OF_MEMORY || c.status == CHOLMOD_INVALID)
    throw std::runtime_error(std::string("static path: CHOLMOD ") + what + " failed (status " +
                             std::to_string(c.status) + ")");
}

SerialRegions::SerialRegions() {
#ifdef _OPENMP
  if (!omp_in_parallel()) {
    saved_ = omp_get_max_active_levels();
    omp_set_max_active_levels(0);
  }
#endif
}

SerialRegions::~SerialRegions() {
#ifdef _OPENMP
  if (saved_ >= 0) omp_set_max_active_levels(saved_);
#endif
}

cholmod_sparse upper_triangle(std::size_t n, const std::vector<Index>& p, const std::vector<Index>& i, double* x) {
  cholmod_sparse A{};
  A.nrow = A.ncol = n;
  A.nzmax = i.size();
  A.p = const_cast<Index*>(p.data());  // CHOLMOD reads them only; its type has no const
  A.i = const_cast<Index*>(i.data());
  A.x = x;
  A.stype = 1;  // symmetric, upper triangle stored
  A.itype = CHOLMOD_LONG;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

void modify(bool update, std::vector<Column>& columns, cholmod_factor* L, Common& cm) {
  if (columns.empty()) return;
  std::size_t nnz = 0;
  for (Column& col : columns) {
    std::sort(col.begin(), col.end());
    nnz += col.size();
  }
  cholmod_sparse* C = cholmod_l_allocate_sparse(L->n, columns.size(), nnz, 1, 1, 0, CHOLMOD_REAL, &cm.c);
  cm.check(C != nullptr, "allocation of an update");
  Index* cp = static_cast<Index*>(C->p);
  Index* ci = static_cast<Index*>(C->i);
  double* cx = static_cast<double*>(C->x);
  Index at = 0;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    cp[j] = at;
    for (const auto& [row, v] : columns[j]) ci[at] = row, cx[at++] = v;
  }
  cp[columns.size()] = at;
  const int done = cholmod_l_updown(update ? 1 : 0, C, L, &cm.c);
  cholmod_l_free_sparse(&C, &cm.c);
  // A downdate that leaves K singular is reported as not positive definite, not as an error:
  // the factor's pivots then say so (StaticFactor::ok).
  cm.check(done != 0 || cm.c.status == CHOLMOD_NOT_POSDEF, "update");
}

namespace {

// K_ff's upper triangle in compressed columns (free columns in order, so each column's free
// rows come out sorted) and the right-hand sides f_f - K_fp u_p.
struct FreeSystem {
  std::vector<Index> colp, rowi;
  std::vector<double> vals;
  Eigen::MatrixXd rhs;
};

FreeSystem free_system(const Eigen::SparseMatrix<double>& K, const std::vector<int>& free_index, int nf,
                       const Eigen::MatrixXd& f, const Eigen::MatrixXd& u) {
  FreeSystem s;
  s.rhs = Eigen::MatrixXd::Zero(nf, u.cols());
  for (std::size_t d = 0; d < free_index.size(); ++d)
    if (free_index[d] >= 0) s.rhs.row(free_index[d]) = f.row(Eigen::Index(d));
  s.colp.reserve(std::size_t(nf) + 1);
  for (int col = 0; col < K.outerSize(); ++col) {
    const int j = free_index[std::size_t(col)];
    if (j >= 0) s.colp.push_back(Index(s.vals.size()));
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int i = free_index[std::size_t(it.row())];
      if (i >= 0 && j >= 0 && i <= j) s.rowi.push_back(i), s.vals.push_back(it.value());
      else if (i >= 0 && j < 0) s.rhs.row(i) -= it.value() * u.row(col);
    }
  }
  s.colp.push_back(Index(s.vals.size()));
  return s;
}

// max over columns of |K_ff x - rhs| / |rhs|, K_ff from its upper triangle.
double relative_residual(const FreeSystem& s, const Eigen::Map<const Eigen::MatrixXd>& x) {
  Eigen::MatrixXd r = -s.rhs;
  for (std::size_t j = 0; j + 1 < s.colp.size(); ++j)
    for (Index q = s.colp[j]; q < s.colp[j + 1]; ++q) {
      const Eigen::Index i = s.rowi[std::size_t(q)], jj = Eigen::Index(j);
      const double v = s.vals[std::size_t(q)];
      r.row(i) += v * x.row(jj);
      if (i != jj) r.row(jj) += v * x.row(i);
    }
  double out = 0;
  for (Eigen::Index c = 0; c < r.cols(); ++c) {
    const double fn = s.rhs.col(c).norm();
    if (fn > 0) out = std::max(out, r.col(c).norm() / fn);
  }
  return out;
}

}  // namespace

bool solve_dirichlet(const Eigen::SparseMatrix<double>& K, const std::vector<int>& free_index, int nf,
                     const Eigen::MatrixXd& f, Eigen::MatrixXd& u, double* residual) {
  if (residual) *residual = 0;
  if (nf == 0) return true;
  FreeSystem s = free_system(K, free_index, nf, f, u);
  Common cm;
  cholmod_sparse A = upper_triangle(std::size_t(nf), s.colp, s.rowi, s.vals.data());
  cholmod_factor* L = cholmod_l_analyze(&A, &cm.c);
  cm.check(L != nullptr, "analysis");
  {
    const SerialRegions serial;
    cholmod_l_factorize(&A, L, &cm.c);
  }
  if (L->minor < L->n || !(cholmod_l_rcond(L, &cm.c) > 1e-12)) {
    cholmod_l_free_factor(&L, &cm.c);
    return false;
  }
  cholmod_dense B{};
  B.nrow = B.d = std::size_t(nf);
  B.ncol = std::size_t(u.cols());
  B.nzmax = B.nrow * B.ncol;
  B.x = s.rhs.data();  // column major, leading dimension nf
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* X = cholmod_l_solve(CHOLMOD_A, L, &B, &cm.c);
  cholmod_l_free_factor(&L, &cm.c);
  cm.check(X != nullptr, "solve");
  const Eigen::Map<const Eigen::MatrixXd> x(static_cast<const double*>(X->x), nf, u.cols());
  if (residual) *residual = relative_residual(s, x);
  for (std::size_t d = 0; d < free_index.size(); ++d)
    if (free_index[d] >= 0) u.row(Eigen::Index(d)) = x.row(free_index[d]);
  cholmod_l_free_dense(&X, &cm.c);
  return true;
}

}  // namespace granlab::cholmod
