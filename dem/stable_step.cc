#include "dem/stable_step.h"

#include "dem/linear_stiffness.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace granlab::dem {

namespace {

double gershgorin(const Eigen::SparseMatrix<double>& A) {
  Eigen::VectorXd row = Eigen::VectorXd::Zero(A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) row[it.row()] += std::abs(it.value());
  return row.size() ? row.maxCoeff() : 0.0;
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
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k < m; ++k) {
    T(k, k) = alpha[k];
    if (k + 1 < m) T(k, k + 1) = T(k + 1, k) = beta[k];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T);
  theta = es.eigenvalues()[m - 1];
  resid = std::abs(beta[m - 1] * es.eigenvectors()(m - 1, m - 1));
}

}  // namespace

StableStep stable_step(const Particles& p, const Bonds& b, const ContactParams* contacts) {
  StableStep out;
  const Eigen::SparseMatrix<double> A = scaled_bond_stiffness(p, b);
  const double lam_g = gershgorin(A);
  out.omega_gershgorin = std::sqrt(lam_g);
  double lam = 0, lam_low = 0;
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
