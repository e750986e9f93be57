#include "dem/trim.h"

#include <algorithm>
#include <stdexcept>

#include "dem/clusters.h"
#include "dem/deposit.h"
#include "dem/fields.h"
#include "dem/porosity.h"

namespace granlab::dem {

namespace {

template <class T>
void compact(std::vector<T>& v, const std::vector<char>& keep) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (keep[k]) v[n++] = v[k];
  v.resize(n);
}

void compact_particles(Particles& p, const std::vector<char>& keep) {
  for_each_particle_field([&](const Field&, auto& v) { compact(v, keep); }, p);
}

void compact_bonds(Bonds& b, const std::vector<char>& keep) {
  for_each_bond_field([&](const Field&, auto& v) { compact(v, keep); }, b);
}

}  // namespace

std::size_t keep_particles(World& w, const std::vector<char>& keep) {
  if (!w.groups.empty()) throw std::invalid_argument("keep_particles: the groups are chosen already");
  std::vector<std::int32_t> index(w.p.size(), -1);
  std::int32_t n = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k)
    if (keep[k]) index[k] = n++;
  std::vector<char> keep_bond(w.bonds.size());
  for (std::size_t b = 0; b < w.bonds.size(); ++b) keep_bond[b] = keep[w.bonds.i[b]] && keep[w.bonds.j[b]];
  compact_particles(w.p, keep);
  compact_bonds(w.bonds, keep_bond);
  for (std::size_t b = 0; b < w.bonds.size(); ++b) w.bonds.i[b] = index[w.bonds.i[b]], w.bonds.j[b] = index[w.bonds.j[b]];
  return keep_bond.size() - w.bonds.size();
}

std::vector<char> largest_bonded_cluster(const World& w) {
  const std::size_t n = w.p.size();
  const std::vector<std::int32_t> label = bond_clusters(n, w.bonds, [&](std::size_t b) { return !w.bonds.broken[b]; });
  std::vector<int> size(n, 0);
  for (std::size_t k = 0; k < n; ++k) ++size[std::size_t(label[k])];
  const std::int32_t best = std::int32_t(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<char> keep(n);
  for (std::size_t k = 0; k < n; ++k) keep[k] = label[k] == best;
  return keep;
}

TrimReport trim_deposit(World& w, Trim mode) {
  TrimReport rep;
  if (mode == Trim::kNone) return rep;
  const Window win = bulk_window(w.p, w.box_width_m);
  const bool sides = mode == Trim::kBulk;
  std::vector<char> keep(w.p.size());
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    const double x = w.p.x[k], y = w.p.y[k];
    keep[k] = y <= win.y1 && (!sides || (x >= win.x0 && x <= win.x1));
    rep.outside += !keep[k];
  }
  rep.bonds = keep_particles(w, keep);
  const std::vector<char> cluster = largest_bonded_cluster(w);
  rep.loose = std::size_t(std::count(cluster.begin(), cluster.end(), 0));
  rep.bonds += keep_particles(w, cluster);
  if (sides) {
    // The window's sides become the box's; a rigid shift leaves every bond as it was made.
    for (std::size_t k = 0; k < w.p.size(); ++k) w.p.x[k] -= win.x0;
    w.box_width_m = win.x1 - win.x0;
  }
  measure_packing(w.p, w.box_width_m, w.height_m, w.porosity);
  return rep;
}

}  // namespace granlab::dem
