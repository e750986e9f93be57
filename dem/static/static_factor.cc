#include "dem/static/static_factor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/bond_kernel.h"
#include "core/cholmod_util.h"
#include "dem/linear_stiffness.h"

namespace granlab::dem {

using cholmod::Column;
using cholmod::Index;

// The numeric state of K: its values on the analysed pattern, the intact bonds of every
// particle, and the stand-in diagonal of dofs without a bond.
struct Assembly {
  std::vector<double> Kx;
  std::vector<int> intact;
  double unit_diagonal = 1;
};

// The reference state of a sweep: its K, its bonds' stiffnesses and its factor (LDL^T, ready
// for updates).
struct Reference {
  Assembly K;
  std::vector<double> kn, ks, kr;
  std::vector<std::uint8_t> broken;
  cholmod_factor* L = nullptr;
};

struct StaticAnalysis::Impl {
  cholmod::Common cm;
  std::size_t particles = 0, bonds = 0;
  StaticLoading load;
  std::vector<Index> index;             // global dof -> free dof, -1 when prescribed
  std::vector<Index> colp, rowi;        // K's upper triangle over the free dofs (CSC)
  std::vector<Index> row_of_L;          // free dof -> its row in the permuted factor
  std::vector<double> u_prescribed;     // every dof's prescribed value (0 on free dofs)
  std::vector<std::int32_t> boundary;   // bonds touching a prescribed dof
  cholmod_factor* symbolic = nullptr;
  double flops = 0, entries = 0;        // of one factorisation, of L
  double update_budget = 1;             // pending rank-1 updates worth one factorisation
  std::unique_ptr<Reference> reference;

  Index nfree() const { return Index(row_of_L.size()); }
  Index position(Index r, Index c) const {
    const auto b = rowi.begin() + colp[c], e = rowi.begin() + colp[c + 1];
    return Index(std::lower_bound(b, e, r) - rowi.begin());
  }
  // A cholmod_sparse view of K's pattern with values x (length rowi.size()).
  cholmod_sparse view(double* x) const { return cholmod::upper_triangle(std::size_t(nfree()), colp, rowi, x); }
};

namespace {

// The free dofs, the prescribed values and the bonds that carry them into the right-hand side.
void number_dofs(const Particles& p, const Bonds& b, StaticAnalysis::Impl& a) {
  const std::size_t ndof = 3 * p.size();
  std::vector<char> prescribed(ndof, 0);
  a.u_prescribed.assign(ndof, 0.0);
  for (int k : a.load.fixed) prescribed[3 * k] = prescribed[3 * k + 1] = prescribed[3 * k + 2] = 1;
  for (int k : a.load.driven) {
    prescribed[3 * k] = prescribed[3 * k + 1] = prescribed[3 * k + 2] = 1;
    a.u_prescribed[3 * k] = a.load.ux_m;
    a.u_prescribed[3 * k + 1] = a.load.uy_m;
  }
  a.index.assign(ndof, -1);
  Index nfree = 0;
  for (std::size_t d = 0; d < ndof; ++d)
    if (!prescribed[d]) a.index[d] = nfree++;
  a.row_of_L.assign(std::size_t(nfree), 0);
  for (std::size_t k = 0; k < b.size(); ++k)
    if (prescribed[3 * b.i[k]] || prescribed[3 * b.j[k]]) a.boundary.push_back(std::int32_t(k));
}

// The pattern of K: particle q's dofs couple to those of q and its bonded neighbours.
void build_pattern(const Particles& p, const Bonds& b, StaticAnalysis::Impl& a) {
  const std::size_t n = p.size();
  std::vector<std::vector<std::int32_t>> adj(n);
  for (std::size_t q = 0; q < n; ++q) adj[q].push_back(std::int32_t(q));
  for (std::size_t k = 0; k < b.size(); ++k) {
    adj[b.i[k]].push_back(b.j[k]);
    adj[b.j[k]].push_back(b.i[k]);
  }
  a.colp.assign(std::size_t(a.nfree()) + 1, 0);
  for (std::size_t q = 0; q < n; ++q) {
    std::sort(adj[q].begin(), adj[q].end());
    adj[q].erase(std::unique(adj[q].begin(), adj[q].end()), adj[q].end());
    for (int c = 0; c < 3; ++c) {
      const Index col = a.index[3 * q + c];
      if (col < 0) continue;
      a.colp[col] = Index(a.rowi.size());
      // Free dofs are numbered in global order, so these rows come out sorted.
      for (std::int32_t r : adj[q])
        for (int c2 = 0; c2 < 3; ++c2) {
          const Index row = a.index[3 * std::size_t(r) + c2];
          if (row >= 0 && row <= col) a.rowi.push_back(row);
        }
    }
    std::vector<std::int32_t>().swap(adj[q]);
  }
  a.colp[std::size_t(a.nfree())] = Index(a.rowi.size());
}

}  // namespace

StaticAnalysis::StaticAnalysis(const Particles& p, const Bonds& b, const StaticLoading& load)
    : impl_(std::make_unique<Impl>()) {
  Impl& a = *impl_;
  a.particles = p.size();
  a.bonds = b.size();
  a.load = load;
  number_dofs(p, b, a);
  build_pattern(p, b, a);
  if (a.nfree() == 0) return;
  std::vector<double> zeros(a.rowi.size(), 0.0);
  cholmod_sparse A = a.view(zeros.data());
  a.symbolic = cholmod_l_analyze(&A, &a.cm.c);
  a.cm.check(a.symbolic != nullptr, "analysis");
  // A rank-1 update costs about a column path of L, a factorisation fl flops: past about
  // fl / lnz pending columns a new factorisation is the cheaper (docs/physics.md 6.2.1).
  a.flops = a.cm.c.fl;
  a.entries = a.cm.c.lnz;
  a.update_budget = std::max(1.0, a.flops / std::max(1.0, a.entries));
  const Index* perm = static_cast<const Index*>(a.symbolic->Perm);
  for (Index r = 0; r < a.nfree(); ++r) a.row_of_L[std::size_t(perm[r])] = r;
}

StaticAnalysis::~StaticAnalysis() {
  if (!impl_) return;
  if (impl_->symbolic) cholmod_l_free_factor(&impl_->symbolic, &impl_->cm.c);
  if (impl_->reference && impl_->reference->L) cholmod_l_free_factor(&impl_->reference->L, &impl_->cm.c);
}

bool StaticAnalysis::fits(const Particles& p, const Bonds& b, const StaticLoading& load) const {
  const Impl& a = *impl_;
  return p.size() == a.particles && b.size() == a.bonds && load.fixed == a.load.fixed &&
         load.driven == a.load.driven && load.ux_m == a.load.ux_m && load.uy_m == a.load.uy_m;
}

std::size_t StaticAnalysis::free_dofs() const { return std::size_t(impl_->nfree()); }
double StaticAnalysis::factor_flops() const { return impl_->flops; }
double StaticAnalysis::factor_entries() const { return impl_->entries; }

namespace {

void add_block(const StaticAnalysis::Impl& a, std::vector<double>& Kx, const BondBlock& B) {
  for (int r = 0; r < 6; ++r) {
    const Index ir = a.index[std::size_t(B.dof[r])];
    if (ir < 0) continue;
    for (int c = 0; c < 6; ++c) {
      const Index ic = a.index[std::size_t(B.dof[c])];
      if (ic >= ir) Kx[std::size_t(a.position(ir, ic))] += B.K[r][c];
    }
  }
}

double& diagonal(const StaticAnalysis::Impl& a, std::vector<double>& Kx, Index d) {
  return Kx[std::size_t(a.colp[d + 1] - 1)];  // the last entry of its column
}

Assembly assemble(const StaticAnalysis::Impl& a, const Particles& p, const Bonds& b) {
  Assembly K;
  K.Kx.assign(a.rowi.size(), 0.0);
  K.intact.assign(p.size(), 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    ++K.intact[std::size_t(b.i[k])];
    ++K.intact[std::size_t(b.j[k])];
    add_block(a, K.Kx, linear_bond_block(p, b, k));
  }
  double dmax = 0;
  for (Index d = 0; d < a.nfree(); ++d) dmax = std::max(dmax, diagonal(a, K.Kx, d));
  if (dmax > 0) K.unit_diagonal = dmax;
  for (std::size_t q = 0; q < p.size(); ++q)
    if (K.intact[q] == 0)
      for (int c = 0; c < 3; ++c)
        if (const Index d = a.index[3 * q + c]; d >= 0) diagonal(a, K.Kx, d) = K.unit_diagonal;
  return K;
}

// A numeric factor of K (values Kx) on the analysed pattern; L->minor < n when K is not
// positive definite.
cholmod_factor* factorise(const StaticAnalysis::Impl& a, std::vector<double>& Kx, cholmod::Common& cm) {
  cholmod_factor* L = cholmod_l_copy_factor(a.symbolic, &cm.c);
  cm.check(L != nullptr, "copy of the analysis");
  cholmod_sparse A = a.view(Kx.data());
  const cholmod::SerialRegions serial;
  cholmod_l_factorize(&A, L, &cm.c);
  cm.check(cm.c.status == CHOLMOD_OK || cm.c.status == CHOLMOD_NOT_POSDEF, "factorisation");
  return L;
}

template <class T>
void copy_array(const void* from, void* to, std::size_t n) {
  std::copy_n(static_cast<const T*>(from), n, static_cast<T*>(to));
}

// W made equal to the simplicial factor R in W's own arrays, as cholmod_l_copy_factor would
// make it in new ones: every array the updates and solves read (pattern, values, column list,
// ordering) and the flags. W keeps its capacity when it is the larger (the free space at the
// tail of the column list is then larger: where CHOLMOD moves a grown column, not its
// values). False when W is of another kind or size (then it is copied afresh).
bool restore_factor(const cholmod_factor* R, cholmod_factor* W, cholmod::Common& cm) {
  if (!W || R->is_super || W->is_super || W->n != R->n || W->is_ll != R->is_ll || W->xtype != R->xtype ||
      W->itype != R->itype || W->dtype != R->dtype || W->xtype != CHOLMOD_REAL || W->IPerm || R->IPerm)
    return false;
  if (W->nzmax < R->nzmax) cm.check(cholmod_l_reallocate_factor(R->nzmax, W, &cm.c) != 0, "working factor");
  const std::size_t n = R->n;
  copy_array<Index>(R->Perm, W->Perm, n);
  copy_array<Index>(R->ColCount, W->ColCount, n);
  copy_array<Index>(R->p, W->p, n + 1);
  copy_array<Index>(R->nz, W->nz, n);
  copy_array<Index>(R->next, W->next, n + 2);
  copy_array<Index>(R->prev, W->prev, n + 2);
  copy_array<Index>(R->i, W->i, R->nzmax);
  copy_array<double>(R->x, W->x, R->nzmax);
  W->minor = R->minor;
  W->ordering = R->ordering;
  W->is_monotonic = R->is_monotonic;
  return true;
}

}  // namespace

// The memory of one factor at a time: CHOLMOD's workspace (Common), K, the factor, the load
// F, the residual R and the solve's X, Y, E (cholmod_l_solve2 reuses them when they fit).
struct StaticWorkspace::Impl {
  cholmod::Common cm;
  Assembly K;
  cholmod_factor* L = nullptr;
  cholmod_dense *F = nullptr, *R = nullptr, *X = nullptr, *Y = nullptr, *E = nullptr;
  std::size_t factor_allocations = 0;
  bool in_use = false;

  ~Impl() {
    if (L) cholmod_l_free_factor(&L, &cm.c);
    for (cholmod_dense** d : {&F, &R, &X, &Y, &E})
      if (*d) cholmod_l_free_dense(d, &cm.c);
  }
  // A zero n-vector in F.
  double* zero_load(std::size_t n) {
    if (F && F->nrow == n && F->ncol == 1) {
      std::fill_n(static_cast<double*>(F->x), n, 0.0);
    } else {
      if (F) cholmod_l_free_dense(&F, &cm.c);
      F = cholmod_l_zeros(n, 1, CHOLMOD_REAL, &cm.c);
      cm.check(F != nullptr, "allocation of the load");
    }
    return static_cast<double*>(F->x);
  }
  // R = F.
  void copy_load() {
    if (R && R->nrow == F->nrow && R->ncol == 1) {
      cm.check(cholmod_l_copy_dense2(F, R, &cm.c) != 0, "copy of the load");
    } else {
      if (R) cholmod_l_free_dense(&R, &cm.c);
      R = cholmod_l_copy_dense(F, &cm.c);
      cm.check(R != nullptr, "copy of the load");
    }
  }
};

StaticWorkspace::StaticWorkspace() : impl_(std::make_unique<Impl>()) {}
StaticWorkspace::~StaticWorkspace() = default;
std::size_t StaticWorkspace::factor_allocations() const { return impl_->factor_allocations; }
const void* StaticWorkspace::factor_values() const { return impl_->L ? impl_->L->x : nullptr; }

void StaticAnalysis::factorise_reference(const Particles& p, const Bonds& b) {
  Impl& a = *impl_;
  if (!(p.size() == a.particles && b.size() == a.bonds))
    throw std::invalid_argument("static path: the reference state is of another geometry");
  if (a.nfree() == 0) return;
  auto ref = std::make_unique<Reference>();
  ref->K = assemble(a, p, b);
  ref->kn = b.kn;
  ref->ks = b.ks;
  ref->kr = b.kr;
  ref->broken = b.broken;
  ref->L = factorise(a, ref->K.Kx, a.cm);
  if (ref->L->minor < ref->L->n) {  // singular: every factor starts afresh
    cholmod_l_free_factor(&ref->L, &a.cm.c);
    return;
  }
  // To the dynamic LDL^T form the updates work on, once here rather than in every copy.
  a.cm.check(cholmod_l_change_factor(CHOLMOD_REAL, 0, 0, 0, 0, ref->L, &a.cm.c) != 0, "conversion to LDL^T");
  if (a.reference && a.reference->L) cholmod_l_free_factor(&a.reference->L, &a.cm.c);
  a.reference = std::move(ref);
}

// The factor's state lives in its workspace, its own or one it borrows (and leaves there).
struct StaticFactor::Impl {
  const StaticAnalysis::Impl& a;
  std::unique_ptr<StaticWorkspace> own;
  StaticWorkspace::Impl& ws;
  cholmod::Common& cm;
  Assembly& K;
  cholmod_factor*& L;
  std::size_t updates = 0, factorisations = 0, updates_since_factor = 0;
  double residual = 0;
  int ok_state = -1;  // -1: not yet checked since the last change
  std::vector<Column> pending_up, pending_down;  // changes in K not yet in the factor

  Impl(const StaticAnalysis::Impl& an, StaticWorkspace* borrowed)
      : a(an),
        own(borrowed ? nullptr : std::make_unique<StaticWorkspace>()),
        ws(borrowed ? borrowed->impl() : own->impl()),
        cm(ws.cm),
        K(ws.K),
        L(ws.L) {
    if (ws.in_use) throw std::logic_error("static path: a workspace serves one factor at a time");
    ws.in_use = true;
  }
  ~Impl() { ws.in_use = false; }
  void refactorise() {
    if (L) cholmod_l_free_factor(&L, &cm.c);
    L = factorise(a, K.Kx, cm);
    ++factorisations;
    updates_since_factor = 0;
    ok_state = -1;
    pending_up.clear();
    pending_down.clear();
  }
  void commit();
  bool start_from_reference(const Particles& p, const Bonds& b, StaticFactor& self);
};

// The pending changes go into the factor as updates, or, past the budget, by a new
// factorisation of K (which already holds them). Updates before downdates, so that a
// particle's stand-in diagonal is in place before its last bond leaves.
void StaticFactor::Impl::commit() {
  const std::size_t rank = pending_up.size() + pending_down.size();
  if (rank == 0) return;
  if (double(rank) > a.update_budget) return refactorise();
  for (auto* cols : {&pending_up, &pending_down})
    for (Column& col : *cols)
      for (auto& e : col) e.first = a.row_of_L[std::size_t(e.first)];
  cholmod::modify(true, pending_up, L, cm);
  cholmod::modify(false, pending_down, L, cm);
  updates += rank;
  updates_since_factor += rank;
  ok_state = -1;
  pending_up.clear();
  pending_down.clear();
}

// From the reference when b only breaks or softens its bonds: a copy of its factor (in the
// workspace's memory when it fits), and the differences as pending changes.
bool StaticFactor::Impl::start_from_reference(const Particles& p, const Bonds& b, StaticFactor& self) {
  const Reference* ref = a.reference.get();
  if (!ref) return false;
  std::vector<std::size_t> changed;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (ref->broken[k]) {
      if (!b.broken[k]) return false;  // a bond the reference lacks: not a downdate
      continue;
    }
    if (b.broken[k] || b.kn[k] != ref->kn[k] || b.ks[k] != ref->ks[k] || b.kr[k] != ref->kr[k]) changed.push_back(k);
  }
  K = ref->K;  // into the workspace's arrays, as the factor below
  if (!restore_factor(ref->L, L, cm)) {
    if (L) cholmod_l_free_factor(&L, &cm.c);
    L = cholmod_l_copy_factor(ref->L, &cm.c);
    cm.check(L != nullptr, "copy of the reference factor");
    ++ws.factor_allocations;
  }
  for (std::size_t k : changed) self.change_bond(p, b, k, ref->kn[k], ref->ks[k], ref->kr[k]);
  return true;
}

StaticFactor::StaticFactor(const StaticAnalysis& an, const Particles& p, const Bonds& b, const StaticLoading& load,
                           StaticWorkspace* ws)
    : impl_(std::make_unique<Impl>(an.impl(), ws)) {
  if (!an.fits(p, b, load))
    throw std::invalid_argument("static path: the analysis is of another geometry or loading");
  Impl& f = *impl_;
  if (f.a.nfree() == 0) {  // nothing free: no factor (a borrowed one may be of another sample)
    if (f.L) cholmod_l_free_factor(&f.L, &f.cm.c);
    return;
  }
  if (f.start_from_reference(p, b, *this)) return;
  f.K = assemble(f.a, p, b);
  f.refactorise();
}

StaticFactor::~StaticFactor() = default;

bool StaticFactor::ok() {
  Impl& f = *impl_;
  if (!f.L) return true;  // nothing free: trivially solvable
  f.commit();
  if (f.ok_state < 0) f.ok_state = f.L->minor == f.L->n && cholmod_l_rcond(f.L, &f.cm.c) > kSingularPivot;
  return f.ok_state == 1;
}

void StaticFactor::change_bond(const Particles& p, const Bonds& b, std::size_t k, double kn0, double ks0,
                               double kr0) {
  Impl& f = *impl_;
  const StaticAnalysis::Impl& a = f.a;
  if (a.nfree() == 0) return;
  const bool broken = b.broken[k] != 0;
  const double dk[3] = {(broken ? 0.0 : b.kn[k]) - kn0, (broken ? 0.0 : b.ks[k]) - ks0,
                        (broken ? 0.0 : b.kr[k]) - kr0};
  const BondGradients G = bond_gradients(p, b, k);
  const double* g[3] = {G.gn, G.gs, G.gr};
  const BondBlock dK = bond_block(G, dk[0], dk[1], dk[2]);
  add_block(a, f.K.Kx, dK);
  // dK = sum_t dk_t g_t g_t^T: one column sqrt|dk_t| g_t per term, an update or a downdate.
  for (int t = 0; t < 3; ++t) {
    if (dk[t] == 0) continue;
    Column col;
    const double s = std::sqrt(std::abs(dk[t]));
    for (int r = 0; r < 6; ++r)
      if (const Index d = a.index[std::size_t(G.dof[r])]; d >= 0 && g[t][r] != 0) col.emplace_back(d, s * g[t][r]);
    if (!col.empty()) (dk[t] > 0 ? f.pending_up : f.pending_down).push_back(std::move(col));
  }
  if (!broken) return;
  for (std::int32_t q : {b.i[k], b.j[k]}) {
    if (--f.K.intact[std::size_t(q)] != 0) continue;
    // Its last bond: the particle's dofs get the stand-in diagonal.
    for (int c = 0; c < 3; ++c)
      if (const Index d = a.index[3 * std::size_t(q) + c]; d >= 0) {
        diagonal(a, f.K.Kx, d) += f.K.unit_diagonal;
        f.pending_up.push_back({{d, std::sqrt(f.K.unit_diagonal)}});
      }
  }
}

Eigen::VectorXd StaticFactor::solve(const Particles& p, const Bonds& b) {
  Impl& f = *impl_;
  const StaticAnalysis::Impl& a = f.a;
  Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(a.u_prescribed.data(), Eigen::Index(a.u_prescribed.size()));
  if (!f.L) return u;
  f.commit();
  // f = -K_fp u_p: the prescribed dofs' columns moved to the right-hand side.
  StaticWorkspace::Impl& ws = f.ws;
  double* fx = ws.zero_load(std::size_t(a.nfree()));
  for (std::int32_t k : a.boundary) {
    if (b.broken[std::size_t(k)]) continue;
    const BondBlock B = linear_bond_block(p, b, std::size_t(k));
    for (int r = 0; r < 6; ++r) {
      const Index ir = a.index[std::size_t(B.dof[r])];
      if (ir < 0) continue;
      for (int c = 0; c < 6; ++c)
        if (a.index[std::size_t(B.dof[c])] < 0) fx[ir] -= B.K[r][c] * a.u_prescribed[std::size_t(B.dof[c])];
    }
  }
  cholmod_sparse A = a.view(f.K.Kx.data());
  const double fnorm = cholmod_l_norm_dense(ws.F, 2, &f.cm.c);
  for (int attempt = 0; attempt < 2; ++attempt) {
    // cholmod_l_solve's own arithmetic, into the workspace's X, Y, E.
    f.cm.check(cholmod_l_solve2(CHOLMOD_A, f.L, ws.F, nullptr, &ws.X, nullptr, &ws.Y, &ws.E, &f.cm.c) != 0, "solve");
    // r = f - K x, K from its stored upper triangle.
    ws.copy_load();
    double minus_one[2] = {-1, 0}, one[2] = {1, 0};
    cholmod_l_sdmult(&A, 0, minus_one, one, ws.X, ws.R, &f.cm.c);
    f.residual = fnorm > 0 ? cholmod_l_norm_dense(ws.R, 2, &f.cm.c) / fnorm : 0.0;
    if (!(f.residual > kRefactorResidual) || attempt == 1 || f.updates_since_factor == 0) break;
    f.refactorise();
  }
  const double* x = static_cast<const double*>(ws.X->x);
  for (std::size_t d = 0; d < a.index.size(); ++d)
    if (a.index[d] >= 0) u[Eigen::Index(d)] = x[a.index[d]];
  return u;
}

std::size_t StaticFactor::updates() const { return impl_->updates; }
std::size_t StaticFactor::factorisations() const { return impl_->factorisations; }
double StaticFactor::last_residual() const { return impl_->residual; }

}  // namespace granlab::dem
