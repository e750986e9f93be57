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

}  // namespace granlab::cholmod
