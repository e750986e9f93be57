#include "network/effective_elastic.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/errors.h"
#include "dem/clusters.h"
#include "dem/linear_stiffness.h"
#include "core/cholmod_util.h"
#include "network/power_cells.h"

namespace granlab::network {

namespace {

// Free particles in a cluster that no intact bond ties to a prescribed particle: no field of
// the boundary loads them, and K over them is singular (rigid motion of the cluster).
void mark_floating(const dem::Bonds& b, WindowNetwork& net) {
  const std::size_t n = net.free.size();
  const std::vector<std::int32_t> label =
      dem::bond_clusters(n, b, [&](std::size_t k) { return !b.broken[k] && net.free[b.i[k]] && net.free[b.j[k]]; });
  std::vector<std::uint8_t> anchored(n, 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const std::size_t i = b.i[k], j = b.j[k];
    if (net.free[i] && !net.free[j]) anchored[std::size_t(label[i])] = 1;
    if (net.free[j] && !net.free[i]) anchored[std::size_t(label[j])] = 1;
  }
  net.floating.assign(n, 0);
  for (std::size_t q = 0; q < n; ++q)
    if (net.free[q] && !anchored[std::size_t(label[q])]) net.floating[q] = 1, ++net.n_floating;
}

double distance_to_edge(double x, double y, const dem::Window& w) {
  return std::min(std::min(x - w.x0, w.x1 - x), std::min(y - w.y0, w.y1 - y));
}

// Voigt vectors of a bond direction (docs/physics.md section 10.2): u_n = L a.e, u_s = Rs s.e.
Eigen::Vector3d normal_mode(double nx, double ny) { return {nx * nx, ny * ny, nx * ny}; }
Eigen::Vector3d shear_mode(double nx, double ny) { return {-nx * ny, nx * ny, 0.5 * (nx * nx - ny * ny)}; }

// The one-step relaxation fields: each free particle moved by -K_ii^-1 r_i, r = K U, its
// neighbours held (docs/physics.md section 10.2).
Eigen::MatrixXd relaxation_fields(const Eigen::SparseMatrix<double>& K, const Eigen::MatrixXd& U,
                                  const std::vector<std::uint8_t>& free) {
  const std::size_t n = free.size();
  std::vector<Eigen::Matrix3d> Kii(n, Eigen::Matrix3d::Zero());
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it)
      if (it.row() / 3 == col / 3) Kii[std::size_t(col / 3)](it.row() % 3, col % 3) += it.value();
  const Eigen::MatrixXd r = K * U;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(U.rows(), U.cols());
  for (std::size_t q = 0; q < n; ++q) {
    if (!free[q] || Kii[q].isZero(0.0)) continue;  // a particle with no bond feels no force
    const Eigen::LDLT<Eigen::Matrix3d> block(Kii[q]);
    D.middleRows(Eigen::Index(3 * q), 3) = -block.solve(r.middleRows(Eigen::Index(3 * q), 3));
  }
  return D;
}

// U^T K D (D^T K D)^+ D^T K U: the energy the relaxation directions take off the affine
// field. Directions of D^T K D below round-off of its largest are dropped (a lattice whose
// affine field is in equilibrium has D = 0).
Eigen::Matrix3d ritz_reduction(const Eigen::Matrix3d& B, const Eigen::Matrix3d& G, std::size_t& rank) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (G + G.transpose()));
  const double top = eig.eigenvalues().maxCoeff();
  Eigen::Matrix3d Ginv = Eigen::Matrix3d::Zero();
  rank = 0;
  for (int k = 0; k < 3; ++k) {
    const double lambda = eig.eigenvalues()(k);
    if (!(top > 0) || !(lambda > 1e-12 * top)) continue;
    Ginv += eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose() / lambda;
    ++rank;
  }
  return B * Ginv * B.transpose();
}

Eigen::Matrix3d energy_form(const Eigen::SparseMatrix<double>& K, const Eigen::MatrixXd& X, double A) {
  const Eigen::Matrix3d C = X.transpose() * (K * X) / A;
  return 0.5 * (C + C.transpose());
}

void check_finite(const Eigen::Matrix3d& C, const char* what) {
  if (!C.allFinite()) throw ResultError(std::string("network model: the ") + what + " stiffness is not finite");
}

// The exact estimate's fields (docs/physics.md section 10.3): the boundary layer on the affine
// field, every free particle in equilibrium, K_ff x = -K_fp u_p, with one CHOLMOD factor for
// the three fields (core/cholmod_util.h); floating clusters held at u = 0 (they carry nothing).
Eigen::MatrixXd exact_fields(const Eigen::SparseMatrix<double>& K, const Eigen::MatrixXd& U, const WindowNetwork& net,
                             double& residual) {
  std::vector<int> free_index(std::size_t(U.rows()), -1);
  int nf = 0;
  Eigen::MatrixXd X = U;
  for (std::size_t q = 0; q < net.free.size(); ++q) {
    for (std::size_t c = 0; c < 3; ++c)
      if (net.free[q] && !net.floating[q]) free_index[3 * q + c] = nf++;
    if (net.floating[q]) X.middleRows(Eigen::Index(3 * q), 3).setZero();
  }
  if (!cholmod::solve_dirichlet(K, free_index, nf, Eigen::MatrixXd::Zero(U.rows(), U.cols()), X, &residual))
    throw ResultError("network model: the stiffness of the window's free particles is singular (a cluster that "
                      "no bond ties to the boundary layer and that was not recognised as floating)");
  if (!X.allFinite() || !std::isfinite(residual))
    throw ResultError("network model: the exact solve gave a non-finite field (residual " + std::to_string(residual) +
                      ")");
  return X;
}

}  // namespace

double segment_fraction_in_window(double ax, double ay, double bx, double by, const dem::Window& w) {
  const double dx = bx - ax, dy = by - ay;
  double t0 = 0.0, t1 = 1.0;
  // Each edge as p t <= q (Liang-Barsky).
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - w.x0, w.x1 - ax, ay - w.y0, w.y1 - ay};
  for (int e = 0; e < 4; ++e) {
    if (p[e] == 0.0) {
      if (q[e] < 0.0) return 0.0;
      continue;
    }
    const double t = q[e] / p[e];
    if (p[e] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t1 > t0 ? t1 - t0 : 0.0;
}

dem::Window disks_extent(const dem::Particles& p) {
  dem::Window e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (std::size_t q = 0; q < p.size(); ++q) {
    e.x0 = std::min(e.x0, p.x[q] - p.r[q]), e.x1 = std::max(e.x1, p.x[q] + p.r[q]);
    e.y0 = std::min(e.y0, p.y[q] - p.r[q]), e.y1 = std::max(e.y1, p.y[q] + p.r[q]);
  }
  return e;
}

// The window's region is the union of the inside particles' power cells (docs/physics.md
// section 10.1): A their area, w_k the fraction of bond k's segment in them. On a lattice
// the cells of particles clear of the surface are the unit cells, so A and the bond line
// count exactly one periodic cell per inside particle, wherever the rectangle's edges fall.
WindowNetwork window_network(const dem::Particles& p, const dem::Bonds& b, const dem::Window& w,
                             const dem::Window& box, SurfaceCells surface) {
  WindowNetwork net;
  net.window = w;
  net.box = box;
  net.window_area_m2 = (w.x1 - w.x0) * (w.y1 - w.y0);
  if (!(net.window_area_m2 > 0)) throw ResultError("network model: the window is empty");
  const std::size_t n = p.size();
  net.inside.assign(n, 0);
  for (std::size_t q = 0; q < n; ++q)
    net.inside[q] = p.x[q] >= w.x0 && p.x[q] <= w.x1 && p.y[q] >= w.y0 && p.y[q] <= w.y1;
  PowerCells cells = power_cells(p, net.inside, box);
  for (std::size_t q = 0; q < n; ++q) {
    net.n_on_box += net.inside[q] && cells.on_box[q];
    if (net.inside[q] && cells.on_box[q] && surface == SurfaceCells::kLeaveOut)
      net.inside[q] = 0, cells.cell[q] = {}, cells.area_m2[q] = 0.0;
  }
  net.cell_area_m2 = cells.area_m2;
  std::vector<std::uint8_t> boundary(n, 0);
  for (std::size_t q = 0; q < n; ++q) {
    if (!net.inside[q]) continue;
    net.area_m2 += cells.area_m2[q];
    net.solid_area_m2 += M_PI * p.r[q] * p.r[q];
    boundary[q] = distance_to_edge(p.x[q], p.y[q], w) < 2.0 * p.r[q];
  }
  if (!(net.area_m2 > 0))
    throw ResultError("network model: no particle owns a cell in the window (no centre in it, or only the surface's)");
  net.weight = bond_fractions_in_cells(p, b, cells);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const std::size_t i = b.i[k], j = b.j[k];
    net.weighted_bonds += net.weight[k];
    if (net.inside[i] && net.inside[j]) ++net.n_bonds_inside;
    // Bonds that reach outside the cells join prescribed particles only: the weights never
    // enter a free particle's equilibrium.
    const bool partial = net.weight[k] < 1.0;
    if (net.inside[i] && (!net.inside[j] || partial)) boundary[i] = 1;
    if (net.inside[j] && (!net.inside[i] || partial)) boundary[j] = 1;
  }
  net.free.assign(n, 0);
  for (std::size_t q = 0; q < n; ++q) {
    net.n_inside += net.inside[q];
    net.n_boundary += boundary[q];
    net.free[q] = net.inside[q] && !boundary[q];
    net.n_free += net.free[q];
  }
  mark_floating(b, net);
  net.coordination = net.n_inside ? 2.0 * net.weighted_bonds / double(net.n_inside) : 0.0;
  return net;
}

Eigen::SparseMatrix<double> weighted_stiffness(const dem::Particles& p, const dem::Bonds& b,
                                               const std::vector<double>& weight) {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(b.size() * 36);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k] || weight[k] == 0.0) continue;
    const dem::BondBlock B = dem::linear_bond_block(p, b, k);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        if (B.K[r][c] != 0.0) trip.emplace_back(B.dof[r], B.dof[c], weight[k] * B.K[r][c]);
  }
  const Eigen::Index n = Eigen::Index(3 * p.size());
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());
  return K;
}

Eigen::MatrixXd affine_fields(const dem::Particles& p, const dem::Window& w) {
  const double xc = 0.5 * (w.x0 + w.x1), yc = 0.5 * (w.y0 + w.y1);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(Eigen::Index(3 * p.size()), 3);
  for (std::size_t q = 0; q < p.size(); ++q) {
    const Eigen::Index d = Eigen::Index(3 * q);
    const double x = p.x[q] - xc, y = p.y[q] - yc;
    U(d, 0) = x;            // eps_xx = 1
    U(d + 1, 1) = y;        // eps_yy = 1
    U(d, 2) = 0.5 * y;      // gamma_xy = 1: eps_xy = eps_yx = 1/2
    U(d + 1, 2) = 0.5 * x;
  }
  return U;
}

Eigen::Matrix3d affine_closed_form(const dem::Particles& p, const dem::Bonds& b, const std::vector<double>& weight,
                                   double area_m2) {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k] || weight[k] == 0.0) continue;
    const std::size_t i = b.i[k], j = b.j[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], L = std::hypot(dx, dy);
    const double nx = dx / L, ny = dy / L, Rs = p.r[i] + p.r[j];
    const Eigen::Vector3d a = normal_mode(nx, ny), s = shear_mode(nx, ny);
    C += weight[k] * (b.kn[k] * L * L * a * a.transpose() + b.ks[k] * Rs * Rs * s * s.transpose());
  }
  return C / area_m2;
}

Eigen::Matrix3d love_weber_stress(const dem::Particles& p, const dem::Bonds& b, const std::vector<double>& weight,
                                  double area_m2, const Eigen::MatrixXd& fields) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k] || weight[k] == 0.0) continue;
    const dem::BondBlock B = dem::linear_bond_block(p, b, k);
    const std::size_t i = b.i[k], j = b.j[k];
    const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i];
    for (int m = 0; m < fields.cols(); ++m) {
      // The gradient of the bond's energy at j's translations: the force j exerts on the bond.
      double fx = 0, fy = 0;
      for (int c = 0; c < 6; ++c) {
        const double u = fields(B.dof[c], m);
        fx += B.K[3][c] * u;
        fy += B.K[4][c] * u;
      }
      S(0, m) += weight[k] * fx * lx;
      S(1, m) += weight[k] * fy * ly;
      S(2, m) += weight[k] * 0.5 * (fx * ly + fy * lx);
    }
  }
  return S / area_m2;
}

ElasticEstimates effective_elastic(const dem::Particles& p, const dem::Bonds& b, const dem::Window& w) {
  return effective_elastic(p, b, w, disks_extent(p));
}

ElasticEstimates effective_elastic(const dem::Particles& p, const dem::Bonds& b, const dem::Window& w,
                                   const dem::Window& box, SurfaceCells surface) {
  ElasticEstimates e;
  e.net = window_network(p, b, w, box, surface);
  const WindowNetwork& net = e.net;
  if (!(net.weighted_bonds > 0))
    throw ResultError("network model: no intact bond crosses the window");
  if (net.n_free == net.n_floating)
    throw ResultError("network model: the window has no free particle tied to its boundary layer (" +
                      std::to_string(net.n_inside) + " inside, " + std::to_string(net.n_boundary) + " boundary)");
  const double A = net.area_m2;
  const Eigen::SparseMatrix<double> K = weighted_stiffness(p, b, net.weight);
  e.affine_fields = affine_fields(p, w);
  const Eigen::MatrixXd& U = e.affine_fields;
  e.affine = energy_form(K, U, A);

  e.relaxation_fields = relaxation_fields(K, U, net.free);
  const Eigen::MatrixXd& D = e.relaxation_fields;
  const Eigen::MatrixXd KD = K * D;
  const Eigen::Matrix3d B = U.transpose() * KD, G = D.transpose() * KD;
  e.ritz = e.affine - ritz_reduction(B, G, e.ritz_rank) / A;
  e.ritz = 0.5 * (e.ritz + e.ritz.transpose());
  e.local = energy_form(K, U + D, A);

  e.exact_fields = exact_fields(K, U, net, e.exact_residual);
  e.exact = energy_form(K, e.exact_fields, A);
  check_finite(e.affine, "affine");
  check_finite(e.ritz, "Rayleigh-Ritz");
  check_finite(e.local, "locally relaxed");
  check_finite(e.exact, "exact");
  return e;
}

UniaxialModuli uniaxial_moduli(const Eigen::Matrix3d& C) {
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(C);
  if (!lu.isInvertible()) throw ResultError("network model: the plane stiffness is singular (no uniaxial moduli)");
  const Eigen::Matrix3d S = lu.inverse();
  UniaxialModuli m;
  m.E_x_Pa = 1.0 / S(0, 0);
  m.E_y_Pa = 1.0 / S(1, 1);
  m.nu_xy = -S(0, 1) / S(0, 0);
  m.nu_yx = -S(0, 1) / S(1, 1);
  return m;
}

}  // namespace granlab::network
