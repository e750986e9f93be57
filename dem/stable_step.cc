#include "dem/stable_step.h"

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
// Per bond only the line direction and r_s / d are kept (24 bytes), per dof its scale.
struct BondOperator {
  const Particles& p;
  const Bonds& b;
  std::vector<double> nx, ny, q;  // per bond: unit bond line, (r_i + r_j) / d
  std::vector<double> s;          // per dof: 1/sqrt(m) or 1/sqrt(I), 0 for kinematic ones
  std::size_t dofs() const { return s.size(); }
};

BondOperator bond_operator(const Particles& p, const Bonds& b) {
  BondOperator op{p, b, {}, {}, {}, {}};
  op.s.resize(3 * p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    op.s[3 * k] = op.s[3 * k + 1] = std::sqrt(p.inv_m[k]);
    op.s[3 * k + 2] = std::sqrt(p.inv_I[k]);
  }
  op.nx.resize(b.size()), op.ny.resize(b.size()), op.q.resize(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const int i = b.i[k], j = b.j[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
    op.nx[k] = dx / d, op.ny[k] = dy / d, op.q[k] = (p.r[i] + p.r[j]) / d;
  }
  return op;
}

// The gradients of one bond over (x_i, y_i, phi_i, x_j, y_j, phi_j), as bond_gradients
// (dem/bond_kernel.h) gives them, from the kept geometry.
void gradients(const BondOperator& op, std::size_t k, double gn[6], double gs[6], double gr[6]) {
  const double nx = op.nx[k], ny = op.ny[k], q = op.q[k];
  const double ri = op.p.r[op.b.i[k]], rj = op.p.r[op.b.j[k]];
  const double g[3][6] = {{-nx, -ny, 0, nx, ny, 0}, {q * ny, -q * nx, -ri, -q * ny, q * nx, -rj}, {0, 0, -1, 0, 0, 1}};
  std::copy(g[0], g[0] + 6, gn), std::copy(g[1], g[1] + 6, gs), std::copy(g[2], g[2] + 6, gr);
}

// y = A x, bond by bond in index order (deterministic whatever the thread count).
void apply(const BondOperator& op, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  y.setZero();
  const double* s = op.s.data();
  const Bonds& b = op.b;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const int di = 3 * b.i[k], dj = 3 * b.j[k];
    const int dof[6] = {di, di + 1, di + 2, dj, dj + 1, dj + 2};
    double gn[6], gs[6], gr[6], xs[6];
    gradients(op, k, gn, gs, gr);
    double an = 0, as = 0, ar = 0;
    for (int a = 0; a < 6; ++a) {
      xs[a] = s[dof[a]] * x[dof[a]];
      an += gn[a] * xs[a], as += gs[a] * xs[a], ar += gr[a] * xs[a];
    }
    an *= b.kn[k], as *= b.ks[k], ar *= b.kr[k];
    for (int a = 0; a < 6; ++a) y[dof[a]] += s[dof[a]] * (an * gn[a] + as * gs[a] + ar * gr[a]);
  }
}

// Gershgorin's max_r sum_c |A_rc| without the matrix: each particle's own 3 x 3 block is
// summed over its bonds before the absolute value is taken (as the assembled matrix sums
// it); a pair's off-diagonal block belongs to its one bond.
double gershgorin(const BondOperator& op) {
  const std::size_t n = op.dofs() / 3;
  std::vector<double> own(9 * n, 0.0), off(op.dofs(), 0.0);
  const double* s = op.s.data();
  const Bonds& b = op.b;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const int pa[2] = {b.i[k], b.j[k]};
    double gn[6], gs[6], gr[6];
    gradients(op, k, gn, gs, gr);
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) {
        const int ra = 3 * pa[a / 3] + a % 3, rc = 3 * pa[c / 3] + c % 3;
        const double v = s[ra] * s[rc] * (b.kn[k] * gn[a] * gn[c] + b.ks[k] * gs[a] * gs[c] + b.kr[k] * gr[a] * gr[c]);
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
// theta within |beta_m s_m| + O(eps |A|) of an eigenvalue, and inside the spectrum.
void lanczos_max_basis_free(const BondOperator& op, int steps, double& theta, double& resid) {
  const int n = int(op.dofs());
  steps = std::min(steps, n);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> nd;
  Eigen::VectorXd v(n), v_prev = Eigen::VectorXd::Zero(n), w(n);
  for (int k = 0; k < n; ++k) v[k] = nd(rng);
  v.normalize();
  std::vector<double> alpha, beta;
  double beta_prev = 0;
  for (int m = 0; m < steps; ++m) {
    apply(op, v, w);
    alpha.push_back(v.dot(w));
    w -= alpha.back() * v + beta_prev * v_prev;
    beta_prev = w.norm();
    beta.push_back(beta_prev);
    if (beta_prev < 1e-12 * std::abs(alpha.back())) break;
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
    if (b.count_intact() == 0) {
      out.method = "no bonds";
      return;
    }
    double theta = 0, r = 0;
    lanczos_max_basis_free(op, kLanczosSteps, theta, r);
    lam_low = theta;
    lam = std::min(theta + r, lam_g);
    out.method = "Lanczos without basis (" + std::to_string(kLanczosSteps) + " steps) + residual bound";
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
