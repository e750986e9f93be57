#include "dem/linear_stiffness.h"

#include <cmath>
#include <vector>

#include "dem/bond_kernel.h"

namespace granlab::dem {

BondBlock linear_bond_block(const Particles& p, const Bonds& b, std::size_t k) {
  return bond_block(bond_gradients(p, b, k), b.kn[k], b.ks[k], b.kr[k]);
}

Eigen::SparseMatrix<double> scaled_bond_stiffness(const Particles& p, const Bonds& b) {
  const int n = int(p.size());
  // 1/sqrt(mass) of every dof; kinematic dofs are removed by a zero scale.
  std::vector<double> s(3 * n);
  for (int k = 0; k < n; ++k) {
    s[3 * k] = s[3 * k + 1] = std::sqrt(p.inv_m[k]);
    s[3 * k + 2] = std::sqrt(p.inv_I[k]);
  }
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(b.size() * 3 * 36);
  for_each_stiffness_entry(p, b, [&](int r, int c, double v) {
    const double sv = v * s[r] * s[c];
    if (sv != 0.0) trip.emplace_back(r, c, sv);
  });
  Eigen::SparseMatrix<double> A(3 * n, 3 * n);
  A.setFromTriplets(trip.begin(), trip.end());
  return A;
}

}  // namespace granlab::dem
