#include "dem/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/bond_stiffness.h"

namespace granlab::dem {

int World::group_index(const std::string& name) const {
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (groups[g].name == name) return int(g);
  return -1;
}

void update_bond_stiffness(World& w, std::size_t k) {
  Bonds& b = w.bonds;
  const BondGeometry g{w.p.r[b.i[k]], w.p.r[b.j[k]], b.d0[k], b.b[k], b.c[k]};
  const BondStiffness s = bond_stiffness(g, w.material.E_Pa, w.material.nu);
  b.kn[k] = s.kn;
  b.ks[k] = s.ks;
  b.kr[k] = s.kr;
}

void add_bond(World& w, int i, int j) {
  Bonds& b = w.bonds;
  const double dx = w.p.x[j] - w.p.x[i], dy = w.p.y[j] - w.p.y[i];
  const double rmin = std::min(w.p.r[i], w.p.r[j]);
  const double ang = std::atan2(dy, dx);
  b.i.push_back(i);
  b.j.push_back(j);
  b.d0.push_back(std::hypot(dx, dy));
  b.theta0.push_back(ang);
  b.theta.push_back(ang);
  b.ux.push_back(std::cos(ang));
  b.uy.push_back(std::sin(ang));
  b.b.push_back(w.material.alpha * rmin);
  b.c.push_back(w.material.beta * rmin);
  b.kn.push_back(0);
  b.ks.push_back(0);
  b.kr.push_back(0);
  b.broken.push_back(0);
  update_bond_stiffness(w, b.size() - 1);
}

std::size_t bond_pairs_within(World& w, double gap_m) {
  const std::size_t n = w.p.size(), before = w.bonds.size();
  // Sort by x so that each particle only looks at neighbours within reach.
  std::vector<std::int32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = std::int32_t(k);
  std::sort(order.begin(), order.end(), [&](int a, int c) { return w.p.x[a] < w.p.x[c]; });
  const double rmax = n ? *std::max_element(w.p.r.begin(), w.p.r.end()) : 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    const int i = order[a];
    for (std::size_t c = a + 1; c < n; ++c) {
      const int j = order[c];
      if (w.p.x[j] - w.p.x[i] > 2 * rmax + gap_m) break;
      const double gap = std::hypot(w.p.x[j] - w.p.x[i], w.p.y[j] - w.p.y[i]) - w.p.r[i] - w.p.r[j];
      if (gap < gap_m) add_bond(w, std::min(i, j), std::max(i, j));
    }
  }
  return w.bonds.size() - before;
}

void apply_kinematics(World& w) {
  for (const Drive& d : w.drives)
    for (int k : w.groups.at(d.group).members) {
      w.p.inv_m[k] = 0.0;
      w.p.inv_I[k] = 0.0;
    }
}

}  // namespace granlab::dem
