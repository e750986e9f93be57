#include "continuum/fracture.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cholmod_util.h"
#include "core/errors.h"

namespace granlab::continuum {

Vec solve_static(const ElasticOperator& elastic, const std::vector<std::pair<int, double>>& prescribed,
                 const Vec& f_ext) {
  const int n = elastic.num_dofs();
  Vec u = Vec::Zero(n);
  std::vector<int> free_index(n, 0);
  for (const auto& [d, value] : prescribed) {
    free_index[d] = -1;
    u[d] = value;
  }
  int nf = 0;
  for (int d = 0; d < n; ++d)
    if (free_index[d] == 0) free_index[d] = nf++;
    else free_index[d] = -1;
  const Eigen::SparseMatrix<double> K = elastic.stiffness();  // column-major, rows sorted
  Eigen::MatrixXd U = u;
  if (!cholmod::solve_dirichlet(K, free_index, nf, f_ext, U))
    throw InputError("static solve: stiffness singular; the boundary conditions do not restrain rigid motion");
  return U.col(0);
}

void add_edge_traction(const Mesh& mesh, const std::vector<int>& nodes, const Eigen::Vector2d& t, Vec& f) {
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const double l = (mesh.x[nodes[k]] - mesh.x[nodes[k - 1]]).norm();
    f.segment<2>(2 * nodes[k - 1]) += 0.5 * l * t;
    f.segment<2>(2 * nodes[k]) += 0.5 * l * t;
  }
}

double j_integral(const Mesh& mesh, const ElasticOperator& elastic, const Vec& u, const CrackTip& tip,
                  double r_in, double r_out) {
  auto q_of = [&](int node) {
    const Eigen::Vector2d d = mesh.x[node] - tip.x;
    const double r = std::max(std::abs(d.x()), std::abs(d.y()));
    return std::clamp((r_out - r) / (r_out - r_in), 0.0, 1.0);
  };
  const Eigen::Vector2d d1 = tip.direction.normalized();
  double J = 0.0;
  const auto& els = elastic.elements();
  for (int e = 0; e < static_cast<int>(els.size()); ++e) {
    const Element& el = els[e];
    Eigen::Vector2d grad_q = Eigen::Vector2d::Zero();
    Eigen::Matrix2d grad_u = Eigen::Matrix2d::Zero();  // grad_u(i, k) = du_i / dx_k
    for (int a = 0; a < 3; ++a) {
      const int n = el.node[a];
      const double q = q_of(n);
      grad_q += q * Eigen::Vector2d(el.b[a], el.c[a]);
      for (int i = 0; i < 2; ++i) {
        grad_u(i, 0) += el.b[a] * u[2 * n + i];
        grad_u(i, 1) += el.c[a] * u[2 * n + i];
      }
    }
    if (grad_q.squaredNorm() == 0.0) continue;
    const Eigen::Vector3d eps = elastic.strain(e, u);
    const Eigen::Vector3d s = elastic.material().C * eps;
    Eigen::Matrix2d sigma;
    sigma << s[0], s[2], s[2], s[1];
    const double W = 0.5 * s.dot(eps);
    const Eigen::Vector2d du_dx1 = grad_u * d1;
    // sigma_ij du_i/dx_1 q_,j - W d1_j q_,j
    J += el.area_m2 * ((sigma * grad_q).dot(du_dx1) - W * d1.dot(grad_q));
  }
  return J;
}

double k_from_j(double J, double E_prime) { return std::sqrt(std::max(J, 0.0) * E_prime); }

DisplacementCorrelation displacement_correlation(const Mesh& mesh, const std::vector<int>& lower,
                                                 const std::vector<int>& upper, const Vec& u,
                                                 const Eigen::Vector2d& tip, double E_prime,
                                                 double r_min, double r_max) {
  DisplacementCorrelation dc;
  const double pi = std::acos(-1.0);
  for (std::size_t k = 0; k < lower.size(); ++k) {
    const double r = (mesh.x[lower[k]] - tip).norm();
    if (r < r_min || r > r_max) continue;
    const double delta = u[2 * upper[k] + 1] - u[2 * lower[k] + 1];
    dc.r_m.push_back(r);
    dc.K_apparent.push_back(E_prime * delta / 8.0 * std::sqrt(2 * pi / r));
  }
  const int n = static_cast<int>(dc.r_m.size());
  if (n < 2) throw InputError("displacement correlation: need at least two crack-face nodes between r_min and r_max of the tip");
  // delta^2 / r = (8 K / E')^2 / (2 pi) (1 + B' r): regress y = (K_app)^2 = A' + B r.
  double sr = 0, sy = 0, srr = 0, sry = 0;
  for (int k = 0; k < n; ++k) {
    const double y = dc.K_apparent[k] * dc.K_apparent[k] * (dc.K_apparent[k] > 0 ? 1 : -1);
    sr += dc.r_m[k];
    sy += y;
    srr += dc.r_m[k] * dc.r_m[k];
    sry += dc.r_m[k] * y;
  }
  const double slope = (n * sry - sr * sy) / (n * srr - sr * sr);
  dc.K_Pa_sqrt_m = std::sqrt(std::max((sy - slope * sr) / n, 0.0));
  return dc;
}

double opening_stress_at(const Mesh& mesh, const ElasticOperator& op, const Vec& u, const Eigen::Vector2d& q) {
  double sum = 0.0;
  int count = 0;
  for (int e = 0; e < static_cast<int>(mesh.tri.size()); ++e) {
    // q in the closed triangle: all three barycentric coordinates >= -1e-9.
    const auto& t = mesh.tri[e];
    const Eigen::Vector2d a = mesh.x[t[0]], b = mesh.x[t[1]], c = mesh.x[t[2]];
    auto cross = [](const Eigen::Vector2d& p, const Eigen::Vector2d& r) { return p.x() * r.y() - p.y() * r.x(); };
    const double det = cross(b - a, c - a);
    const double l1 = cross(b - q, c - q) / det, l2 = cross(c - q, a - q) / det;
    if (l1 >= -1e-9 && l2 >= -1e-9 && 1.0 - l1 - l2 >= -1e-9) {
      sum += op.stress(e, u)(1);
      ++count;
    }
  }
  if (count == 0) throw InputError("opening stress: the point (" + std::to_string(q.x()) + ", " + std::to_string(q.y()) +
                                   ") m lies outside the mesh");
  return sum / count;
}

}  // namespace granlab::continuum
