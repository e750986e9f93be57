#include "dem/scene.h"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "dem/crack_growth.h"
#include "dem/deposit.h"
#include "core/errors.h"
#include "core/toml_input.h"
#include "dem/hdf5_io.h"
#include "dem/reorder.h"

namespace granlab::dem {

using input::TableReader;

Scene load_scene(const std::string& path, const std::vector<std::string>& sets) {
  toml::table root = input::read_toml_file(path, "scene", sets);

  Scene sc;
  sc.path = path;
  TableReader top(path, &root, "");
  sc.title = top.string("title", "");

  {
    TableReader r(path, top.table("sample"), "sample");
    sc.source = r.choice("source", "lattice", {"lattice", "deposit"});
    sc.radius_m = r.real("radius_m", 1e-3, 0, 1, true);
    sc.density_kg_m3 = r.real("density_kg_m3", 2650, 0, 1e6, true);
    sc.reorder = r.choice("reorder", "auto", {"auto", "hilbert", "none"});
    if (const toml::table* lt = r.table("lattice")) {
      TableReader l(path, lt, "sample.lattice");
      sc.lattice.kind = l.choice("kind", "square", {"square", "hexagonal"});
      sc.lattice.rows = int(l.integer("rows", 2, 1, 100000));
      sc.lattice.columns = int(l.integer("columns", 2, 1, 100000));
      sc.lattice.gap_m = l.real("gap_m", 0.1 * sc.radius_m, 0, sc.radius_m, true);
      l.finish();
    } else if (sc.source == "lattice") {
      r.fail("lattice", "source = \"lattice\" needs a [sample.lattice] table (kind, rows, columns, gap_m)");
    }
    if (const toml::table* dt = r.table("deposit")) {
      TableReader d(path, dt, "sample.deposit");
      sc.deposit.count = int(d.integer("count", 270, 1, 10000000));
      sc.deposit.width_m = d.real("width_m", 0.042, 0, 1e3, true);
      sc.deposit.radius_spread = d.real("radius_spread", 0.0, 0.0, 0.9);
      sc.deposit.seed = std::uint64_t(d.integer("seed", 1, 0, INT64_MAX));
      sc.deposit.inflate_m = d.real("inflate_m", 0.05e-3, 0, sc.radius_m);
      sc.deposit.friction = d.real("friction", 0.3, 0, 10);
      sc.deposit.settle_time_s = d.real("settle_time_s", 0.0, 0, 1e3);
      d.finish();
    } else if (sc.source == "deposit") {
      r.fail("deposit", "source = \"deposit\" needs a [sample.deposit] table (count, width_m, seed, ...)");
    }
    r.finish();
  }
  {
    TableReader r(path, top.table("bond"), "bond");
    sc.bond.E_Pa = r.real("E_Pa", 20e9, 0, 1e15, true);
    sc.bond.nu = r.real("nu", 0.18, -1, 0.5, true, true);
    sc.bond.alpha = r.real("alpha", 0.5, 0, 1, true);
    sc.bond.beta = r.real("beta", 0.0125, 0, 1, false, true);
    if (!(sc.bond.beta < sc.bond.alpha)) {
      std::ostringstream s;
      s << "value " << sc.bond.beta << " must be below bond.alpha = " << sc.bond.alpha
        << " (the crack lies inside the bond); allowed: [0, alpha)";
      r.fail("beta", s.str());
    }
    sc.bond.K_Ic_Pa_sqrt_m = r.real("K_Ic_Pa_sqrt_m", 1e6, 0, 1e12, true);
    sc.bonding_gap_m = r.real("bonding_gap_m", 0.25e-3, 0, 1, true);
    sc.crack_growth = r.boolean("crack_growth", false);
    if (const toml::node* n = r.node("sever")) {
      const toml::array* a = n->as_array();
      if (!a) r.fail("sever", "expected an array of [i, j] particle pairs");
      for (const auto& e : *a) {
        const toml::array* pr = e.as_array();
        if (!pr || pr->size() != 2 || !pr->get(0)->is_integer() || !pr->get(1)->is_integer())
          r.fail("sever", "expected [i, j] integer pairs");
        sc.sever.push_back({int(*pr->get(0)->value<int64_t>()), int(*pr->get(1)->value<int64_t>())});
      }
    }
    r.finish();
  }
  {
    TableReader r(path, top.table("time"), "time");
    sc.dt_fraction = r.real("dt_fraction", 0.5, 0, 10, true);
    sc.duration_s = r.real("duration_s", 0.0, 0, 1e6);
    sc.steps = std::size_t(r.integer("steps", 0, 0, int64_t(1) << 40));
    sc.sample_every = std::size_t(r.integer("sample_every", 1, 1, int64_t(1) << 40));
    if (sc.steps == 0 && sc.duration_s == 0) r.fail("steps", "give time.steps or time.duration_s (> 0)");
    if (sc.steps != 0 && sc.duration_s != 0) r.fail("steps", "give either time.steps or time.duration_s, not both");
    r.finish();
  }
  if (const toml::table* gt = top.table("gravity")) {
    TableReader r(path, gt, "gravity");
    sc.gravity = true;
    sc.g_m_s2 = r.reals<2>("g_m_s2", {0, -9.81});
    r.finish();
  }
  if (const toml::table* dt = top.table("damping")) {
    TableReader r(path, dt, "damping");
    sc.local_damping = r.real("local", 0.0, 0, 1, false, true);
    r.finish();
  }
  if (const toml::table* ct = top.table("contacts")) {
    TableReader r(path, ct, "contacts");
    sc.contacts = r.boolean("enabled", true);
    sc.contact.kn_N_m = r.real("kn_N_m", 1e9, 0, 1e16, true);
    sc.contact.kt_N_m = r.real("kt_N_m", 0.5 * sc.contact.kn_N_m, 0, 1e16, true);
    sc.contact.damping_ratio = r.real("damping_ratio", 0.1, 0, 1);
    sc.contact.friction = r.real("friction", 0.5, 0, 10);
    sc.contact.skin_m = r.real("skin_m", 0.2 * sc.radius_m, 0, 1, true);
    r.finish();
  }
  if (const toml::array* ga = top.array_of_tables("group")) {
    for (std::size_t k = 0; k < ga->size(); ++k) {
      TableReader r(path, ga->get(k)->as_table(), "group[" + std::to_string(k) + "]");
      GroupSpec g;
      g.name = r.string("name", "");
      if (g.name.empty()) r.fail("name", "every group needs a name");
      g.select = r.choice("select", "", {"lowest", "highest", "bottom_row", "top_row", "box", "all"});
      if (g.select.empty()) r.fail("select", "missing; allowed: lowest, highest, bottom_row, top_row, box, all");
      g.count = int(r.integer("count", 0, 0, 100000000));
      if ((g.select == "lowest" || g.select == "highest") && g.count == 0) r.fail("count", "needed (> 0) for select = " + g.select);
      g.box_m = r.reals<4>("box_m", {0, 0, 0, 0});
      r.finish();
      sc.groups.push_back(g);
    }
  }
  if (const toml::array* da = top.array_of_tables("drive")) {
    for (std::size_t k = 0; k < da->size(); ++k) {
      TableReader r(path, da->get(k)->as_table(), "drive[" + std::to_string(k) + "]");
      DriveSpec d;
      d.group = r.string("group", "");
      auto known = std::find_if(sc.groups.begin(), sc.groups.end(), [&](const GroupSpec& g) { return g.name == d.group; });
      if (known == sc.groups.end()) r.fail("group", "'" + d.group + "' is not a group defined by [[group]]");
      const auto v = r.reals<2>("velocity_m_s", {0, 0});
      d.vx_m_s = v[0];
      d.vy_m_s = v[1];
      d.until_s = r.real("until_s", -1, -1, 1e6);
      r.finish();
      sc.drives.push_back(d);
    }
  }
  if (const toml::table* pt = top.table("probes")) {
    TableReader r(path, pt, "probes");
    sc.regions = int(r.integer("regions", 0, 0, 1000));
    sc.region_component = r.choice("component", "y", {"x", "y"});
    sc.reaction_group = r.string("reaction_group", "");
    if (!sc.reaction_group.empty() &&
        std::none_of(sc.groups.begin(), sc.groups.end(), [&](const GroupSpec& g) { return g.name == sc.reaction_group; }))
      r.fail("reaction_group", "'" + sc.reaction_group + "' is not a group defined by [[group]]");
    r.finish();
  }
  if (const toml::table* it = top.table("initial")) {
    TableReader r(path, it, "initial");
    sc.random_velocity_m_s = r.real("random_velocity_m_s", 0, 0, 1e6);
    sc.random_spin_rad_s = r.real("random_spin_rad_s", 0, 0, 1e9);
    sc.initial_seed = std::uint64_t(r.integer("seed", 1, 0, INT64_MAX));
    r.finish();
  }
  top.finish();
  return sc;
}

void build_lattice(World& w, const LatticeSpec& spec, double R, double rho) {
  const double s = 2.0 * R + spec.gap_m;  // centre spacing
  if (spec.kind == "square") {
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c < spec.columns; ++c) w.p.add(R + c * s, R + r * s, R, rho);
  } else {
    const double h = s * std::sqrt(3.0) / 2.0;
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c < spec.columns; ++c) w.p.add(R + c * s + (r % 2 ? 0.5 * s : 0.0), R + r * h, R, rho);
  }
}

namespace {

std::vector<std::int32_t> select_group(const World& w, const GroupSpec& g, const std::string& file) {
  const Particles& p = w.p;
  const std::size_t n = p.size();
  std::vector<std::int32_t> idx(n);
  for (std::size_t k = 0; k < n; ++k) idx[k] = std::int32_t(k);
  if (g.select == "all") return idx;
  if (g.select == "lowest" || g.select == "highest") {
    if (std::size_t(g.count) > n)
      throw InputError(file + ": group '" + g.name + "': count " + std::to_string(g.count) + " exceeds the " +
                       std::to_string(n) + " particles");
    const bool low = g.select == "lowest";
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return low ? p.y[a] < p.y[b] : p.y[a] > p.y[b]; });
    idx.resize(std::size_t(g.count));
    std::sort(idx.begin(), idx.end());
    return idx;
  }
  std::vector<std::int32_t> out;
  if (g.select == "bottom_row" || g.select == "top_row") {
    const auto [lo, hi] = std::minmax_element(p.y.begin(), p.y.end());
    double rmin = *std::min_element(p.r.begin(), p.r.end());
    const double ref = g.select == "bottom_row" ? *lo : *hi;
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

// Deposition is the costly part of building a sample, and studies rebuild the same sample
// many times: keep it in an HDF5 cache keyed by every generator parameter and the seed.
// GRANLAB_CACHE_DIR chooses the folder ("off" disables); default $HOME/.cache/granlab.
void deposit_cached(World& w, const DepositSpec& d, double R, double rho) {
  std::ostringstream key;
  key.precision(17);
  key << "deposit-v1 count=" << d.count << " width=" << d.width_m << " spread=" << d.radius_spread
      << " seed=" << d.seed << " inflate=" << d.inflate_m << " friction=" << d.friction
      << " settle=" << d.settle_time_s << " R=" << R << " rho=" << rho;
  const char* env = std::getenv("GRANLAB_CACHE_DIR");
  std::string dir = env ? env : "";
  if (dir.empty()) {
    const char* home = std::getenv("HOME");
    dir = std::string(home ? home : "/tmp") + "/.cache/granlab";
  }
  if (dir == "off") {
    deposit_sample(w, d, R, rho);
    return;
  }
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64 of the key names the file
  for (unsigned char ch : key.str()) h = (h ^ ch) * 1099511628211ull;
  char name[40];
  std::snprintf(name, sizeof name, "/sample-%016llx.h5", static_cast<unsigned long long>(h));
  const std::string path = dir + name;
  double width = 0;
  if (read_sample_h5(path, key.str(), w.p, width)) return;
  deposit_sample(w, d, R, rho);
  try {
    std::filesystem::create_directories(dir);
    write_sample_h5(path, w.p, key.str(), d.width_m);
  } catch (const std::exception&) {
    // An unwritable cache only costs time.
  }
}

}  // namespace

World build_world(const Scene& sc) {
  World w;
  w.material = sc.bond;
  if (sc.source == "lattice") {
    build_lattice(w, sc.lattice, sc.radius_m, sc.density_kg_m3);
    double xmax = 0;
    for (std::size_t k = 0; k < w.p.size(); ++k) xmax = std::max(xmax, w.p.x[k] + w.p.r[k]);
    w.box_width_m = xmax;
    measure_packing(w.p, xmax, w.height_m, w.porosity);
    // Nearest neighbours only: bond pairs whose gap is at most the lattice gap (with slack).
    bond_pairs_within(w, sc.lattice.gap_m * 1.5 + 1e-12);
  } else {
    deposit_cached(w, sc.deposit, sc.radius_m, sc.density_kg_m3);
    w.box_width_m = sc.deposit.width_m;
    measure_packing(w.p, w.box_width_m, w.height_m, w.porosity);
    bond_pairs_within(w, sc.bonding_gap_m);
  }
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
  // Memory order, decided once: Hilbert curve for large samples (dem/reorder.h). After the
  // severed pairs, which the scene names by the generator's indices; before the groups,
  // which are chosen by position.
  if (sc.reorder == "hilbert" || (sc.reorder == "auto" && w.p.size() >= kReorderFromParticles)) {
    reorder_world(w, hilbert_order(w.p));
    w.memory_order = sc.reorder == "auto" ? "hilbert curve (auto: " + std::to_string(w.p.size()) + " particles)"
                                          : "hilbert curve (scene)";
  }
  w.gravity = sc.gravity;
  w.gx_m_s2 = sc.g_m_s2[0];
  w.gy_m_s2 = sc.g_m_s2[1];
  w.local_damping = sc.local_damping;
  w.contacts = sc.contacts;
  w.contact = sc.contact;
  for (const auto& g : sc.groups) {
    w.groups.push_back({g.name, select_group(w, g, sc.path)});
    for (int k : w.groups.back().members) w.p.group[k] = int(w.groups.size() - 1);
  }
  for (const auto& d : sc.drives)
    w.drives.push_back({w.group_index(d.group), d.vx_m_s, d.vy_m_s,
                        d.until_s < 0 ? std::numeric_limits<double>::infinity() : d.until_s});
  apply_kinematics(w);
  if (sc.random_velocity_m_s > 0 || sc.random_spin_rad_s > 0) {
    std::mt19937_64 rng(sc.initial_seed);
    std::normal_distribution<double> nd;
    for (std::size_t k = 0; k < w.p.size(); ++k) {
      if (w.p.inv_m[k] == 0) continue;
      w.p.vx[k] = sc.random_velocity_m_s * nd(rng);
      w.p.vy[k] = sc.random_velocity_m_s * nd(rng);
      w.p.w[k] = sc.random_spin_rad_s * nd(rng);
    }
  }
  return w;
}

RegionProbe horizontal_regions(const World& w, int count, int component) {
  RegionProbe probe;
  probe.component = component;
  if (count <= 0) return probe;
  double ylo = HUGE_VAL, yhi = -HUGE_VAL, base = HUGE_VAL;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    base = std::min(base, w.p.y[k]);
    if (w.p.inv_m[k] == 0) continue;
    ylo = std::min(ylo, w.p.y[k]);
    yhi = std::max(yhi, w.p.y[k]);
  }
  probe.regions.assign(std::size_t(count), {});
  const double h = (yhi - ylo) / count;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    if (w.p.inv_m[k] == 0) continue;
    const int r = std::min(count - 1, int((w.p.y[k] - ylo) / h));
    probe.regions[std::size_t(r)].push_back(std::int32_t(k));
  }
  for (int r = 0; r < count; ++r) probe.region_height_m.push_back(ylo + (r + 0.5) * h - base);
  return probe;
}

RunOptions build_run_options(const Scene& sc, const World& w, const StableStep& stable) {
  RunOptions o;
  o.dt_s = sc.dt_fraction * stable.dt_stable_s;
  if (!std::isfinite(o.dt_s) || o.dt_s <= 0)
    throw InputError(sc.path + ": the scene has no stiffness to set a time step (no bonds and no contacts)");
  o.steps = sc.steps ? sc.steps : std::size_t(std::ceil(sc.duration_s / o.dt_s));
  o.sample_every = sc.sample_every;
  o.region_probe = horizontal_regions(w, sc.regions, sc.region_component == "x" ? 0 : 1);
  o.reaction_group = sc.reaction_group.empty() ? -1 : w.group_index(sc.reaction_group);
  if (sc.crack_growth) o.evolution = make_crack_growth(CrackLaw{}, nullptr, false);
  return o;
}

}  // namespace granlab::dem
