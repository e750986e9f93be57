#include "dem/stable_step.h"

#include "core/threads.h"
#include "dem/bond_kernel.h"
#include "dem/linear_stiffness.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace granlab::dem {

namespace {

constexpr int kLanczosSteps = 150;

double gershgorin(const Eigen::SparseMatrix<double>& A) {
  Eigen::VectorXd row = Eigen::VectorXd::Zero(A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) row[it.row()] += std::abs(it.value());
  return row.size() ? row.maxCoeff() : 0.0;
}

// The largest eigenvalue theta of the Lanczos tridiagonal T (alpha on the diagonal, beta
// beside it) and its residual |beta_m s_m|, s the eigenvector's last component.
void ritz_max(const std::vector<double>& alpha, const std::vector<double>& beta, double& theta, double& resid) {
  const int m = int(alpha.size());
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k < m; ++k) {
    T(k, k) = alpha[k];
    if (k + 1 < m) T(k, k + 1) = T(k + 1, k) = beta[k];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T);
  theta = es.eigenvalues()[m - 1];
  resid = std::abs(beta[m - 1] * es.eigenvectors()(m - 1, m - 1));
}

// Lanczos with full reorthogonalisation; returns the largest Ritz value and its residual
// norm |beta_m s_m|, so that an eigenvalue lies in [theta - r, theta + r].
void lanczos_max(const Eigen::SparseMatrix<double>& A, int steps, double& theta, double& resid) {
  const int n = int(A.rows());
  steps = std::min(steps, n);
  Eigen::MatrixXd V(n, steps + 1);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> nd;
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = nd(rng);
  V.col(0) = v.normalized();
  std::vector<double> alpha, beta;
  int m = 0;
  for (; m < steps; ++m) {
    Eigen::VectorXd w = A * V.col(m);
    alpha.push_back(V.col(m).dot(w));
    for (int pass = 0; pass < 2; ++pass) w -= V.leftCols(m + 1) * (V.leftCols(m + 1).transpose() * w);
    const double bnorm = w.norm();
    beta.push_back(bnorm);
    if (bnorm < 1e-12 * std::abs(alpha.back())) { ++m; break; }
    V.col(m + 1) = w / bnorm;
  }
  ritz_max(alpha, beta, theta, resid);
}


// ---- the basis-free path (large systems) ----

// A = S K S applied without assembling it (docs/physics.md section 5.4): per intact bond
// the three gradients of section 3 at the current configuration, with S = M^-1/2:
//     y += S (K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T) S x.
// Per bond a 72-byte record, colour by colour (dem/bond_kernel.h), so that the product runs
// over threads without races and gives the same bits for any thread count; per particle
// the two scales.
struct BondRecord {
  std::int32_t i, j;
  double nx, ny, q;  // unit bond line, (r_i + r_j) / d
  double kn, ks, kr;
  double ri, rj;
};
struct BondOperator {
  std::vector<BondRecord> bonds;          // intact bonds, colour by colour
  std::vector<std::size_t> colour_start;  // colour c is bonds[colour_start[c] .. colour_start[c+1])
  std::vector<double> s;                  // per dof: 1/sqrt(m) or 1/sqrt(I), 0 for kinematic ones
  std::size_t dofs() const { return s.size(); }
};

BondOperator bond_operator(const Particles& p, const Bonds& b) {
  BondOperator op;
  op.s.resize(3 * p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    op.s[3 * k] = op.s[3 * k + 1] = std::sqrt(p.inv_m[k]);
    op.s[3 * k + 2] = std::sqrt(p.inv_I[k]);
  }
  const BondSchedule sched = colour_bonds(b, p.size(), /*ends=*/false);  // its own operator, colour by colour
  op.bonds.reserve(b.count_intact());
  op.colour_start.push_back(0);
  for (std::size_t c = 0; c < sched.colours(); ++c) {
    for (std::size_t q = sched.colour_start[c]; q < sched.colour_start[c + 1]; ++q) {
      const std::size_t k = sched.order[q];
      if (b.broken[k]) continue;
      const int i = b.i[k], j = b.j[k];
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
      op.bonds.push_back({i, j, dx / d, dy / d, (p.r[i] + p.r[j]) / d, b.kn[k], b.ks[k], b.kr[k], p.r[i], p.r[j]});
    }
    op.colour_start.push_back(op.bonds.size());
  }
  return op;
}

// Y += K_b X for the bonds [lo, hi) of one colour, X = S x the scaled displacements. A
// bond's strains are a_n = g_n . X, a_s = g_s . X, a_r = g_r . X, and it adds
// K_n a_n g_n + K_s a_s g_s + K_r a_r g_r: the gradients of dem/bond_law.h written out, the
// operator held to the assembled K by tests/dem/bond_law_test.cc.
void apply_range(const BondOperator& op, const double* __restrict X, double* __restrict Y, std::size_t lo, std::size_t hi) {
  for (std::size_t k = lo; k < hi; ++k) {
    const BondRecord& e = op.bonds[k];
    const std::size_t i = 3 * std::size_t(e.i), j = 3 * std::size_t(e.j);
    const double ex = X[j] - X[i], ey = X[j + 1] - X[i + 1], Pi = X[i + 2], Pj = X[j + 2];
    const double fn = e.kn * (e.nx * ex + e.ny * ey);
    const double fs = e.ks * (e.q * (e.nx * ey - e.ny * ex) - e.ri * Pi - e.rj * Pj);
    const double fr = e.kr * (Pj - Pi);
    const double gx = fn * e.nx - fs * e.q * e.ny, gy = fn * e.ny + fs * e.q * e.nx;  // on j; minus on i
    Y[i] -= gx, Y[i + 1] -= gy, Y[i + 2] -= fs * e.ri + fr;
    Y[j] += gx, Y[j + 1] += gy, Y[j + 2] += fr - fs * e.rj;
  }
}

// y = S K S x: x scaled, then the bonds colour by colour, within a colour over threads in
// static chunks (no two bonds of a colour share a dof, so each entry of y receives its
// terms in colour order whatever the thread count), then y scaled. X is scratch.
void apply(const BondOperator& op, const Eigen::VectorXd& x, Eigen::VectorXd& y, Eigen::VectorXd& X) {
  const Eigen::Map<const Eigen::VectorXd> s(op.s.data(), Eigen::Index(op.s.size()));
  X = s.cwiseProduct(x);
  y.setZero();
  const std::size_t nc = op.colour_start.size() - 1;
#pragma omp parallel
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t lo = op.colour_start[c], hi = op.colour_start[c + 1];
    const std::size_t nt = std::size_t(threads::team_size()), id = std::size_t(threads::thread_id());
    const std::size_t chunk = (hi - lo + nt - 1) / nt, a = std::min(hi, lo + id * chunk);
    apply_range(op, X.data(), y.data(), a, std::min(hi, a + chunk));
#pragma omp barrier
  }
  y.array() *= s.array();
}

// Gershgorin's max_r sum_c |A_rc| without the matrix: each particle's own 3 x 3 block is
// summed over its bonds before the absolute value is taken (as the assembled matrix sums
// it); a pair's off-diagonal block belongs to its one bond.
double gershgorin(const BondOperator& op) {
  const std::size_t n = op.dofs() / 3;
  std::vector<double> own(9 * n, 0.0), off(op.dofs(), 0.0);
  const double* s = op.s.data();
  for (const BondRecord& e : op.bonds) {
    const int pa[2] = {e.i, e.j};
    const BondGradients g = bond_gradients(e.i, e.j, e.nx, e.ny, e.q, e.ri, e.rj);
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) {
        const int ra = g.dof[a], rc = g.dof[c];
        const double v = s[ra] * s[rc] * bond_block_entry(g, e.kn, e.ks, e.kr, a, c);
        if (a / 3 == c / 3) own[9 * std::size_t(pa[a / 3]) + 3 * (a % 3) + c % 3] += v;
        else off[ra] += std::abs(v);
      }
  }
  double g = 0;
  for (std::size_t r = 0; r < op.dofs(); ++r) {
    const std::size_t k = r / 3, a = r % 3;
    double row = off[r];
    for (int c = 0; c < 3; ++c) row += std::abs(own[9 * k + 3 * a + c]);
    g = std::max(g, row);
  }
  return g;
}

// Lanczos by the three-term recurrence alone, keeping three vectors instead of a basis.
// Without reorthogonalisation the basis loses orthogonality once a Ritz value converges,
// which only repeats converged values ("ghosts"); Paige's theorem keeps every Ritz value
// theta within |beta_m s_m| + O(eps |A|) of an eigenvalue, and inside the spectrum. Every
// 10 steps the residual is checked, and the iteration stops once it is below
// kEnoughResidual theta: the estimate theta + r then costs at most that in the step.
constexpr double kEnoughResidual = 1e-3;
void lanczos_max_basis_free(const BondOperator& op, int steps, double& theta, double& resid) {
  const int n = int(op.dofs());
  steps = std::min(steps, n);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> nd;
  Eigen::VectorXd v(n), v_prev = Eigen::VectorXd::Zero(n), w(n), scratch(n);
  for (int k = 0; k < n; ++k) v[k] = nd(rng);
  v.normalize();
  std::vector<double> alpha, beta;
  double beta_prev = 0;
  for (int m = 0; m < steps; ++m) {
    apply(op, v, w, scratch);
    alpha.push_back(v.dot(w));
    w -= alpha.back() * v + beta_prev * v_prev;
    beta_prev = w.norm();
    beta.push_back(beta_prev);
    if (beta_prev <= 1e-12 * std::abs(alpha.back())) break;  // an invariant subspace, or A v = 0
    if ((m + 1) % 10 == 0) {
      ritz_max(alpha, beta, theta, resid);
      if (resid <= kEnoughResidual * theta) return;
    }
    v_prev.swap(v);
    v = w / beta_prev;
  }
  ritz_max(alpha, beta, theta, resid);
}

// The largest eigenvalue of A from the bonds: lam the estimate the step uses, lam_low a
// Ritz value below it (equal when exact), lam_g Gershgorin's bound.
void bond_eigenvalue(const Particles& p, const Bonds& b, std::size_t basis_free_above_dofs, StableStep& out,
                     double& lam, double& lam_low, double& lam_g) {
  lam = lam_low = lam_g = 0;
  if (3 * p.size() > basis_free_above_dofs) {
    const BondOperator op = bond_operator(p, b);
    lam_g = gershgorin(op);
    if (op.bonds.empty()) {
      out.method = "no bonds";
      return;
    }
    double theta = 0, r = 0;
    lanczos_max_basis_free(op, kLanczosSteps, theta, r);
    lam_low = theta;
    lam = std::min(theta + r, lam_g);
    out.method = "Lanczos without basis (up to " + std::to_string(kLanczosSteps) + " steps) + residual bound";
    return;
  }
  const Eigen::SparseMatrix<double> A = scaled_bond_stiffness(p, b);
  lam_g = gershgorin(A);
  if (A.nonZeros() == 0) {
    out.method = "no bonds";
  } else if (A.rows() <= 1800) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(A), Eigen::EigenvaluesOnly);
    lam = lam_low = es.eigenvalues().maxCoeff();
    out.method = "dense eigensolver (exact)";
  } else {
    double theta = 0, r = 0;
    lanczos_max(A, 150, theta, r);
    lam_low = theta;
    lam = std::min(theta + r, lam_g);
    out.method = "Lanczos (150 steps) + residual bound";
  }
}

}  // namespace

Eigen::VectorXd detail::apply_scaled_bond_operator(const Particles& p, const Bonds& b, const Eigen::VectorXd& x) {
  const BondOperator op = bond_operator(p, b);
  Eigen::VectorXd y(x.size()), X(x.size());
  apply(op, x, y, X);
  return y;
}

StableStep stable_step(const Particles& p, const Bonds& b, const ContactParams* contacts,
                       std::size_t basis_free_above_dofs) {
  StableStep out;
  double lam = 0, lam_low = 0, lam_g = 0;
  bond_eigenvalue(p, b, basis_free_above_dofs, out, lam, lam_low, lam_g);
  out.omega_gershgorin = std::sqrt(lam_g);
  if (contacts && contacts->kn_N_m > 0) {
    double m_min = HUGE_VAL;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.inv_m[k] > 0) m_min = std::min(m_min, p.m[k]);
    const double lam_c = 12.0 * (contacts->kn_N_m + 3.0 * contacts->kt_N_m) / m_min;
    // Weyl: the eigenvalue of a sum is at most the sum of the largest eigenvalues.
    lam += lam_c;
    lam_low += lam_c;
    out.method += " + contact bound 12 (k_n + 3 k_t) / m_min";
  }
  out.omega_max = std::sqrt(lam);
  out.omega_lower = std::sqrt(lam_low);
  out.dt_stable_s = lam > 0 ? 2.0 / out.omega_max : HUGE_VAL;
  return out;
}

}  // namespace granlab::dem
