#include "dem/scene/sample.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "dem/bond_geometry.h"
#include "dem/deposit.h"
#include "dem/scene/deposit_cache.h"
#include "dem/reorder.h"
#include "dem/trim.h"

namespace granlab::dem {

void build_lattice(World& w, const LatticeSpec& spec, double R, double rho) {
  const double s = 2.0 * R + spec.gap_m;  // centre spacing
  if (spec.kind == LatticeKind::kSquare) {
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c < spec.columns; ++c) w.p.add(R + c * s, R + r * s, R, rho);
  } else {
    const double h = s * std::sqrt(3.0) / 2.0;
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c < spec.columns; ++c) w.p.add(R + c * s + (r % 2 ? 0.5 * s : 0.0), R + r * h, R, rho);
  }
}

namespace {

void lattice_sample(World& w, const Scene& sc) {
  build_lattice(w, sc.lattice, sc.radius_m, sc.density_kg_m3);
  double xmax = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k) xmax = std::max(xmax, w.p.x[k] + w.p.r[k]);
  w.box_width_m = xmax;
  measure_packing(w.p, xmax, w.height_m, w.porosity);
  // Nearest neighbours only: bond pairs whose gap is at most the lattice gap (with slack).
  bond_pairs_within(w, sc.lattice.gap_m * 1.5 + 1e-12);
}

void deposited_sample(World& w, const Scene& sc) {
  deposit_cached(w, sc.deposit, sc.radius_m, sc.density_kg_m3);
  w.box_width_m = sc.deposit.width_m;
  measure_packing(w.p, w.box_width_m, w.height_m, w.porosity);
  bond_pairs_within(w, sc.bonding_gap_m);
  trim_deposit(w, sc.deposit.trim);  // after the cache, which holds the whole deposit
}

// The scene names severed bonds by their particle pair, in the generator's indices (those of
// the trimmed sample when sample.deposit.trim cuts it).
void sever_pairs(World& w, const Scene& sc) {
  for (const auto& pr : sc.sever) {
    bool found = false;
    for (std::size_t k = 0; k < w.bonds.size(); ++k)
      if ((w.bonds.i[k] == pr[0] && w.bonds.j[k] == pr[1]) || (w.bonds.i[k] == pr[1] && w.bonds.j[k] == pr[0])) {
        w.bonds.broken[k] = 1;
        found = true;
      }
    if (!found)
      throw InputError(sc.path + ": key 'bond.sever': particles " + std::to_string(pr[0]) + " and " +
                       std::to_string(pr[1]) + " are not bonded");
  }
}

// Memory order, decided once: Hilbert curve for large samples (dem/reorder.h).
void order_memory(World& w, const Scene& sc) {
  if (sc.reorder == Reorder::kHilbert || (sc.reorder == Reorder::kAuto && w.p.size() >= kReorderFromParticles)) {
    reorder_world(w, hilbert_order(w.p));
    w.memory_order = sc.reorder == Reorder::kAuto ? "hilbert curve (auto: " + std::to_string(w.p.size()) + " particles)"
                                          : "hilbert curve (scene)";
  }
}

}  // namespace

void build_sample(World& w, const Scene& sc) {
  w.material = sc.bond;
  if (sc.source == Source::kLattice) lattice_sample(w, sc);
  else deposited_sample(w, sc);
  // Each bond's own geometry, drawn in the generator's bond order (the trimmed sample's); the
  // severed pairs before the reordering, which renumbers the particles; the groups after it,
  // since they are chosen by position.
  draw_bond_geometry(w, sc.bond_spread);
  sever_pairs(w, sc);
  order_memory(w, sc);
}

std::vector<std::int32_t> select_group(const World& w, const GroupSpec& g, const std::string& file) {
  const Particles& p = w.p;
  const std::size_t n = p.size();
  std::vector<std::int32_t> idx(n);
  for (std::size_t k = 0; k < n; ++k) idx[k] = std::int32_t(k);
  if (g.select == Select::kAll) return idx;
  if (g.select == Select::kLowest || g.select == Select::kHighest) {
    if (std::size_t(g.count) > n)
      throw InputError(file + ": group '" + g.name + "': count " + std::to_string(g.count) + " exceeds the " +
                       std::to_string(n) + " particles");
    const bool low = g.select == Select::kLowest;
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return low ? p.y[a] < p.y[b] : p.y[a] > p.y[b]; });
    idx.resize(std::size_t(g.count));
    std::sort(idx.begin(), idx.end());
    return idx;
  }
  std::vector<std::int32_t> out;
  if (g.select == Select::kBottomRow || g.select == Select::kTopRow) {
    const auto [lo, hi] = std::minmax_element(p.y.begin(), p.y.end());
    double rmin = *std::min_element(p.r.begin(), p.r.end());
    const double ref = g.select == Select::kBottomRow ? *lo : *hi;
    for (std::size_t k = 0; k < n; ++k)
      if (std::abs(p.y[k] - ref) < 0.5 * rmin) out.push_back(std::int32_t(k));
    return out;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (p.x[k] >= g.box_m[0] && p.y[k] >= g.box_m[1] && p.x[k] <= g.box_m[2] && p.y[k] <= g.box_m[3])
      out.push_back(std::int32_t(k));
  if (out.empty()) throw InputError(file + ": group '" + g.name + "': the box selects no particle");
  return out;
}

void add_groups(World& w, const Scene& sc) {
  for (const auto& g : sc.groups) {
    w.groups.push_back({g.name, select_group(w, g, sc.path)});
    for (int k : w.groups.back().members) w.p.group[k] = int(w.groups.size() - 1);
  }
}

}  // namespace granlab::dem
