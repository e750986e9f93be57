#include "continuum/elastic_operator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "dem/errors.h"

namespace granlab::continuum {

ElasticOperator::ElasticOperator(const Mesh& mesh, const PlaneElasticity& material)
    : material_(material), mass_(Vec::Zero(mesh.num_dofs())) {
  if (!(material.rho_kg_m3 > 0)) throw InputError("continuum: density must be > 0");
  Eigen::LLT<Eigen::Matrix3d> llt(material.C);
  if (llt.info() != Eigen::Success) throw InputError("continuum: plane stiffness C is not positive definite (" + material.description + ")");
  elements_.reserve(mesh.tri.size());
  for (int e = 0; e < static_cast<int>(mesh.tri.size()); ++e) {
    const auto& t = mesh.tri[e];
    const double A = triangle_area(mesh, e);
    if (!(A > 0)) {
      std::ostringstream msg;
      msg << "mesh: element " << e << " has non-positive area " << A << " m^2 (inverted or degenerate)";
      throw InputError(msg.str());
    }
    Element el{t, A, {}, {}};
    for (int i = 0; i < 3; ++i) {
      const auto& pj = mesh.x[t[(i + 1) % 3]];
      const auto& pk = mesh.x[t[(i + 2) % 3]];
      el.b[i] = (pj.y() - pk.y()) / (2 * A);
      el.c[i] = (pk.x() - pj.x()) / (2 * A);
      mass_[2 * t[i]] += material.rho_kg_m3 * A / 3.0;
      mass_[2 * t[i] + 1] += material.rho_kg_m3 * A / 3.0;
    }
    elements_.push_back(el);
  }
  for (int d = 0; d < mass_.size(); ++d)
    if (mass_[d] <= 0) throw InputError("mesh: node " + std::to_string(d / 2) + " belongs to no element");
}

Eigen::Vector3d ElasticOperator::strain(int e, const Vec& u) const {
  const Element& el = elements_[e];
  Eigen::Vector3d eps = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double ux = u[2 * el.node[i]], uy = u[2 * el.node[i] + 1];
    eps[0] += el.b[i] * ux;
    eps[1] += el.c[i] * uy;
    eps[2] += el.c[i] * ux + el.b[i] * uy;
  }
  return eps;
}

// f_e = -A B^T sigma:  f_x,i = -A (b_i s_xx + c_i s_xy),  f_y,i = -A (c_i s_yy + b_i s_xy)
void ElasticOperator::internal_force(const Vec& u, Vec& f) const {
  f.setZero(u.size());
  const Eigen::Matrix3d& C = material_.C;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    const Element& el = elements_[e];
    const Eigen::Vector3d s = C * strain(e, u);
    for (int i = 0; i < 3; ++i) {
      f[2 * el.node[i]] -= el.area_m2 * (el.b[i] * s[0] + el.c[i] * s[2]);
      f[2 * el.node[i] + 1] -= el.area_m2 * (el.c[i] * s[1] + el.b[i] * s[2]);
    }
  }
}

double ElasticOperator::strain_energy(const Vec& u) const {
  double U = 0.0;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    const Eigen::Vector3d eps = strain(e, u);
    U += 0.5 * elements_[e].area_m2 * eps.dot(material_.C * eps);
  }
  return U;
}

Eigen::Matrix<double, 6, 6> ElasticOperator::element_stiffness(int e) const {
  const Element& el = elements_[e];
  Eigen::Matrix<double, 3, 6> B = Eigen::Matrix<double, 3, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    B(0, 2 * i) = el.b[i];
    B(1, 2 * i + 1) = el.c[i];
    B(2, 2 * i) = el.c[i];
    B(2, 2 * i + 1) = el.b[i];
  }
  return el.area_m2 * B.transpose() * material_.C * B;
}

Eigen::SparseMatrix<double> ElasticOperator::stiffness() const {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(36 * elements_.size());
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    const auto Ke = element_stiffness(e);
    const auto& n = elements_[e].node;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) trip.emplace_back(2 * n[a / 2] + a % 2, 2 * n[b / 2] + b % 2, Ke(a, b));
  }
  Eigen::SparseMatrix<double> K(num_dofs(), num_dofs());
  K.setFromTriplets(trip.begin(), trip.end());
  return K;
}

// omega_e^2 = lambda_max(K_e) / (rho A / 3): the element mass is rho A / 3 on every dof.
double ElasticOperator::omega_max_element_bound() const {
  double w2 = 0.0;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(element_stiffness(e), Eigen::EigenvaluesOnly);
    w2 = std::max(w2, eig.eigenvalues().maxCoeff() / (material_.rho_kg_m3 * elements_[e].area_m2 / 3.0));
  }
  return std::sqrt(w2);
}

double ElasticOperator::omega_max_power(int iterations) const {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Vec x(num_dofs()), f(num_dofs());
  for (int d = 0; d < x.size(); ++d) x[d] = uni(rng);
  double lambda = 0.0;
  // Iterate on the symmetric form M^-1/2 K M^-1/2 so the Rayleigh quotient is monotone.
  const Vec s = mass_.cwiseSqrt().cwiseInverse();
  for (int it = 0; it < iterations; ++it) {
    x.normalize();
    internal_force(s.cwiseProduct(x), f);
    const Vec y = -s.cwiseProduct(f);
    lambda = x.dot(y);
    x = y;
  }
  return std::sqrt(std::max(lambda, 0.0));
}

}  // namespace granlab::continuum
