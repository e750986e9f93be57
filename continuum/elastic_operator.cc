#include "continuum/elastic_operator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <random>
#include <sstream>

#include "core/errors.h"

#ifdef _OPENMP
#include "core/threads.h"
#endif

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
  colour_elements(mesh.num_nodes());
}

// Greedy colouring in element order: each element takes the lowest colour none of its nodes
// has seen. A node of degree d forces at most 3 (d - 1) + 1 colours, so 64 covers any mesh
// whose nodes touch 21 elements or fewer.
void ElasticOperator::colour_elements(int num_nodes) {
  std::vector<std::uint64_t> used(num_nodes, 0);
  std::vector<int> colour(elements_.size());
  int num_colours = 0;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const auto& n = elements_[e].node;
    const std::uint64_t taken = used[n[0]] | used[n[1]] | used[n[2]];
    if (~taken == 0) throw InputError("mesh: a node touches too many elements to colour the force kernel (over 21)");
    int c = 0;
    while (taken >> c & 1u) ++c;
    colour[e] = c;
    num_colours = std::max(num_colours, c + 1);
    for (int i = 0; i < 3; ++i) used[n[i]] |= std::uint64_t{1} << c;
  }
  std::vector<int>& begin = by_colour_.colour_begin;
  begin.assign(num_colours + 1, 0);
  for (int c : colour) ++begin[c + 1];
  for (int c = 0; c < num_colours; ++c) begin[c + 1] += begin[c];
  std::vector<int> next(begin.begin(), begin.end() - 1);
  ElementArrays& a = by_colour_;
  const std::size_t n = elements_.size();
  for (auto* v : {&a.dof0, &a.dof1, &a.dof2}) v->resize(n);
  for (auto* v : {&a.area, &a.b0, &a.b1, &a.b2, &a.c0, &a.c1, &a.c2}) v->resize(n);
  for (std::size_t e = 0; e < n; ++e) {
    const Element& el = elements_[e];
    const int k = next[colour[e]]++;
    a.dof0[k] = 2 * el.node[0], a.dof1[k] = 2 * el.node[1], a.dof2[k] = 2 * el.node[2];
    a.area[k] = el.area_m2;
    a.b0[k] = el.b[0], a.b1[k] = el.b[1], a.b2[k] = el.b[2];
    a.c0[k] = el.c[0], a.c1[k] = el.c[1], a.c2[k] = el.c[2];
  }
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

namespace {

constexpr int kParallelElements = 32768;

}  // namespace

// f_e = -A B^T sigma:  f_x,i = -A (b_i s_xx + c_i s_xy),  f_y,i = -A (c_i s_yy + b_i s_xy),
// colour by colour (continuum/element_kernel.h). Serial and parallel paths visit the same
// coloured order, so they agree bit for bit.
void ElasticOperator::internal_force(const Vec& u, Vec& f) const {
  f.setZero(u.size());
  const ElementArrays& els = by_colour_;
  const double* ud = u.data();
  double* fd = f.data();
  const int num_colours = this->num_colours();
  const Eigen::Matrix3d& M = material_.C;
  const PlaneC C{M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2), M(2, 0), M(2, 1), M(2, 2)};
#ifdef _OPENMP
  // Parallel only for meshes out of L2 cache: below that the serial pass is a few ns per
  // element and the fork plus one barrier per colour cost more than they save (and far more
  // when a core is shared with another process).
  if (els.size() > kParallelElements && threads::max_threads() > 1) {
#pragma omp parallel
    for (int c = 0; c < num_colours; ++c) {
      const int begin = els.colour_begin[c], end = els.colour_begin[c + 1];
      const int threads = threads::team_size(), t = threads::thread_id();
      const int chunk = (end - begin + threads - 1) / threads;
      element_forces(els, std::min(end, begin + t * chunk), std::min(end, begin + (t + 1) * chunk), C, ud, fd);
#pragma omp barrier
    }
    return;
  }
#endif
  for (int c = 0; c < num_colours; ++c) element_forces(els, els.colour_begin[c], els.colour_begin[c + 1], C, ud, fd);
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

// K straight into compressed columns, without triplets (a triplet list is 36 entries per
// element, several hundred MB on the strength checks' finest meshes). The pattern is the
// node adjacency (two nodes sharing an element) times the 2 x 2 dof pairs, rows ascending;
// each entry sums its elements' K_e in element order, the first one assigned, as
// setFromTriplets sums the duplicates of the triplets
//   (2 n_a + i, 2 n_b + j, K_e(2 a + i, 2 b + j)),  elements in order,
// so K is that of the triplets to the last bit (an element adds to an entry at most once).
Eigen::SparseMatrix<double> ElasticOperator::stiffness() const {
  const int num_nodes = num_dofs() / 2, num_elements = static_cast<int>(elements_.size());
  // Node -> elements, then each node's neighbours (itself included), ascending.
  std::vector<int> first_element(num_nodes + 1, 0), node_elements(3 * std::size_t(num_elements));
  for (const Element& el : elements_)
    for (int n : el.node) ++first_element[n + 1];
  for (int n = 0; n < num_nodes; ++n) first_element[n + 1] += first_element[n];
  std::vector<int> next(first_element.begin(), first_element.end() - 1);
  for (int e = 0; e < num_elements; ++e)
    for (int n : elements_[e].node) node_elements[next[n]++] = e;
  std::vector<int> first_neighbour(num_nodes + 1, 0), neighbours, around;
  neighbours.reserve(7 * std::size_t(num_nodes));
  for (int n = 0; n < num_nodes; ++n) {
    around.clear();
    for (int k = first_element[n]; k < first_element[n + 1]; ++k)
      for (int m : elements_[node_elements[k]].node) around.push_back(m);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    neighbours.insert(neighbours.end(), around.begin(), around.end());
    first_neighbour[n + 1] = static_cast<int>(neighbours.size());
  }
  // Column 2 n + j holds the rows 2 m, 2 m + 1 of every neighbour m of n.
  const int dofs = num_dofs();
  const std::size_t nnz = 4 * neighbours.size();
  Eigen::SparseMatrix<double> K(dofs, dofs);
  K.resizeNonZeros(Eigen::Index(nnz));
  int* outer = K.outerIndexPtr();
  int* inner = K.innerIndexPtr();
  double* value = K.valuePtr();
  outer[0] = 0;
  for (int n = 0; n < num_nodes; ++n) {
    const int rows = 2 * (first_neighbour[n + 1] - first_neighbour[n]);
    for (int j = 0; j < 2; ++j) {
      int* col = inner + outer[2 * n + j];
      for (int k = first_neighbour[n]; k < first_neighbour[n + 1]; ++k) *col++ = 2 * neighbours[k], *col++ = 2 * neighbours[k] + 1;
      outer[2 * n + j + 1] = outer[2 * n + j] + rows;
    }
  }
  std::vector<char> assigned(nnz, 0);
  for (int e = 0; e < num_elements; ++e) {
    const auto Ke = element_stiffness(e);
    const auto& n = elements_[e].node;
    for (int b = 0; b < 3; ++b) {
      const int* nb = neighbours.data() + first_neighbour[n[b]];
      const int degree = first_neighbour[n[b] + 1] - first_neighbour[n[b]];
      for (int a = 0; a < 3; ++a) {
        const int pos = static_cast<int>(std::find(nb, nb + degree, n[a]) - nb);
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 2; ++i) {
            const std::size_t slot = std::size_t(outer[2 * n[b] + j]) + 2 * pos + i;
            const double x = Ke(2 * a + i, 2 * b + j);
            value[slot] = assigned[slot] ? value[slot] + x : x;
            assigned[slot] = 1;
          }
      }
    }
  }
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
