// The trimmed deposits (dem/trim.h, sample.deposit.trim): the disks kept are those the bulk
// window (dem/porosity.h) says, exactly the bonds touching a removed disk go, no loose disk or
// cluster is left, the sample is unstressed, a bad value is named, and "none" is the deposit
// as it always was.
#include "dem/trim.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "core/data_dir.h"
#include "core/errors.h"
#include "dem/bond_kernel.h"
#include "dem/scene/build_world.h"
#include "dem/porosity.h"
#include "dem/scene/sample.h"
#include "dem/scene/scene_file.h"
#include "dem/labs/uniaxial.h"
#include "dem/labs/wave_lab.h"

using namespace granlab::dem;

namespace {

const std::string kPaper = granlab::data_path("scenes/paper_wave.toml");

// The deposit's particles and bonds, groups not chosen, with sample.deposit.trim = mode.
World sample_of(const std::string& mode, int seed = 1) {
  World w;
  build_sample(w, load_scene(kPaper, {"sample.deposit.trim=" + mode, "sample.deposit.seed=" + std::to_string(seed)}));
  return w;
}

// Each bond by its particle pair.
std::map<std::pair<int, int>, std::size_t> bonds_by_pair(const World& w) {
  std::map<std::pair<int, int>, std::size_t> m;
  for (std::size_t b = 0; b < w.bonds.size(); ++b) m[{w.bonds.i[b], w.bonds.j[b]}] = b;
  return m;
}

// The index in `whole` of each particle of `cut`, matched by position after undoing the shift.
std::vector<int> origin_of(const World& cut, const World& whole, double dx, double dy) {
  std::vector<int> from(cut.p.size(), -1);
  std::size_t k = 0;
  for (std::size_t q = 0; q < whole.p.size() && k < cut.p.size(); ++q)
    if (std::abs(cut.p.x[k] + dx - whole.p.x[q]) < 1e-12 && std::abs(cut.p.y[k] + dy - whole.p.y[q]) < 1e-12)
      from[k++] = int(q);
  return from;
}

void expect_one_bonded_cluster(const World& w) {
  std::vector<int> bonds(w.p.size(), 0);
  for (std::size_t b = 0; b < w.bonds.size(); ++b) ++bonds[w.bonds.i[b]], ++bonds[w.bonds.j[b]];
  for (std::size_t k = 0; k < w.p.size(); ++k) EXPECT_GT(bonds[k], 0) << k;
  const std::vector<char> c = largest_bonded_cluster(w);
  EXPECT_EQ(std::count(c.begin(), c.end(), 1), std::ptrdiff_t(w.p.size()));
}

// At rest: every bond at its bonding length and angle, so every bond force is zero.
void expect_unstressed(World w) {
  for (std::size_t b = 0; b < w.bonds.size(); ++b) {
    const BondStrain e = bond_strain(w.p, w.bonds, b);
    ASSERT_LT(std::abs(e.u_n) + std::abs(e.u_s), 1e-12 * w.p.r[0]) << b;
    ASSERT_LT(std::abs(e.dpsi), 1e-12) << b;
  }
  add_bond_forces(w.p, w.bonds);
  const double f_ref = 1e-9 * w.bonds.kn[0] * w.p.r[0];  // a bond stretched by 1e-9 R
  for (std::size_t k = 0; k < w.p.size(); ++k) ASSERT_LT(std::hypot(w.p.fx[k], w.p.fy[k]), f_ref) << k;
}

}  // namespace

// The bulk sample: the disks whose centre lies inside the bulk window's sides and below its
// top, the floor layer kept.
TEST(Trim, BulkKeepsTheDisksInsideTheWindowAndTheBondsBetweenThem) {
  for (int seed : {1, 2, 3}) {
    const World whole = sample_of("none", seed), cut = sample_of("bulk", seed);
    const Window win = bulk_window(whole.p, whole.box_width_m);
    const std::vector<int> from = origin_of(cut, whole, win.x0, 0.0);
    std::size_t inside = 0;
    for (std::size_t q = 0; q < whole.p.size(); ++q)
      inside += whole.p.x[q] >= win.x0 && whole.p.x[q] <= win.x1 && whole.p.y[q] <= win.y1;
    for (std::size_t k = 0; k < cut.p.size(); ++k) {
      ASSERT_GE(from[k], 0) << "seed " << seed << ": disk " << k << " is not a disk of the deposit";
      EXPECT_GE(cut.p.x[k], 0.0);
      EXPECT_LE(cut.p.x[k], cut.box_width_m);
      EXPECT_EQ(cut.p.y[k], whole.p.y[from[k]]);  // not moved up or down
      EXPECT_LE(cut.p.y[k], win.y1);
    }
    // The floor layer stays: every disk resting on the floor inside the window's sides.
    auto on_floor = [](const World& w, std::size_t k) { return w.p.y[k] - w.p.r[k] < 0.25e-3; };
    std::size_t floor_whole = 0, floor_cut = 0;
    for (std::size_t q = 0; q < whole.p.size(); ++q)
      floor_whole += on_floor(whole, q) && whole.p.x[q] >= win.x0 && whole.p.x[q] <= win.x1;
    for (std::size_t k = 0; k < cut.p.size(); ++k) floor_cut += on_floor(cut, k);
    EXPECT_EQ(floor_cut, floor_whole) << "seed " << seed;
    EXPECT_GE(floor_cut, 14u) << "seed " << seed;
    EXPECT_LE(cut.p.size(), inside);
    EXPECT_GE(cut.p.size(), inside - 3) << "seed " << seed << ": more than a few loose disks";
    // Exactly the bonds whose both disks stay, with their bonding geometry.
    const auto pairs = bonds_by_pair(whole);
    std::size_t both_kept = 0;
    std::vector<char> kept(whole.p.size(), 0);
    for (int q : from) kept[q] = 1;
    for (std::size_t b = 0; b < whole.bonds.size(); ++b) both_kept += kept[whole.bonds.i[b]] && kept[whole.bonds.j[b]];
    EXPECT_EQ(cut.bonds.size(), both_kept);
    for (std::size_t b = 0; b < cut.bonds.size(); ++b) {
      const auto at = pairs.find({from[cut.bonds.i[b]], from[cut.bonds.j[b]]});
      ASSERT_NE(at, pairs.end()) << b;
      EXPECT_EQ(cut.bonds.d0[b], whole.bonds.d0[at->second]);
      EXPECT_EQ(cut.bonds.theta0[b], whole.bonds.theta0[at->second]);
    }
    EXPECT_NEAR(cut.box_width_m, win.x1 - win.x0, 1e-15);
    expect_one_bonded_cluster(cut);
    expect_unstressed(cut);
  }
}

TEST(Trim, TopRemovesOnlyTheRoughSurfaceAndMovesNothing) {
  const World whole = sample_of("none"), cut = sample_of("top");
  const Window win = bulk_window(whole.p, whole.box_width_m);
  const std::vector<int> from = origin_of(cut, whole, 0.0, 0.0);
  std::size_t below = 0;
  for (std::size_t q = 0; q < whole.p.size(); ++q) below += whole.p.y[q] <= win.y1;
  EXPECT_LE(cut.p.size(), below);
  EXPECT_GE(cut.p.size(), below - 3);
  EXPECT_LT(cut.p.size(), whole.p.size());
  for (std::size_t k = 0; k < cut.p.size(); ++k) {
    ASSERT_GE(from[k], 0) << k;
    EXPECT_EQ(cut.p.x[k], whole.p.x[from[k]]);  // not moved at all
    EXPECT_EQ(cut.p.y[k], whole.p.y[from[k]]);
    EXPECT_LE(cut.p.y[k], win.y1);
  }
  EXPECT_EQ(cut.box_width_m, whole.box_width_m);
  double top = 0;
  for (std::size_t k = 0; k < cut.p.size(); ++k) top = std::max(top, cut.p.y[k] + cut.p.r[k]);
  EXPECT_EQ(cut.height_m, top);
  expect_one_bonded_cluster(cut);
  expect_unstressed(cut);
}

TEST(Trim, LooseClustersGoWithTheirBonds) {
  // Two square patches joined by nothing: 3 x 4 and 2 x 2, then one lone disk.
  World w;
  build_lattice(w, {granlab::dem::LatticeKind::kSquare, 3, 4, 0.1e-3}, 1e-3, 2650.0);
  for (double x : {20e-3, 22.1e-3})
    for (double y : {1e-3, 3.1e-3}) w.p.add(x, y, 1e-3, 2650.0);
  w.p.add(40e-3, 1e-3, 1e-3, 2650.0);
  bond_pairs_within(w, 0.15e-3);
  ASSERT_EQ(w.bonds.size(), 17u + 4u);
  const std::vector<char> c = largest_bonded_cluster(w);
  for (std::size_t k = 0; k < w.p.size(); ++k) EXPECT_EQ(c[k], k < 12 ? 1 : 0) << k;
  EXPECT_EQ(keep_particles(w, c), 4u);
  EXPECT_EQ(w.p.size(), 12u);
  EXPECT_EQ(w.bonds.size(), 17u);
  for (std::size_t b = 0; b < w.bonds.size(); ++b) EXPECT_LT(std::max(w.bonds.i[b], w.bonds.j[b]), 12);
}

TEST(Trim, TheTrimmedSamplesAreGrippedWithoutASingularNetwork) {
  for (const char* mode : {"top", "bulk"}) {
    const Scene sc = load_scene(kPaper, {std::string("sample.deposit.trim=") + mode});
    const World w = build_world(sc);
    const auto& bottom = w.groups.at(w.drives.at(0).group).members;
    EXPECT_EQ(bottom.size(), 20u);
    const Grips g = along_grips(w, w.box_width_m);
    const UniaxialResult u = uniaxial_stiffness(w, g.bottom, g.top, w.box_width_m);
    EXPECT_TRUE(u.ok) << mode;
    const World t = turned_sample(w);
    const Grips gt = across_grips(t);
    const UniaxialResult ut = uniaxial_stiffness(t, gt.bottom, gt.top, t.box_width_m);
    EXPECT_TRUE(ut.ok) << mode;
    expect_unstressed(t);
  }
}

TEST(Trim, TheWaveLabReportsTheTrimmedSample) {
  const Scene sc = load_scene(kPaper, {"sample.deposit.trim=bulk"});
  const World w = build_world(sc);
  const WaveLabResult r = run_wave_lab(sc);
  EXPECT_EQ(r.n_particles, w.p.size());
  EXPECT_EQ(r.n_bonds, w.bonds.count_intact());
  EXPECT_EQ(r.porosity, w.porosity);
  EXPECT_EQ(r.width_m, w.box_width_m);
  EXPECT_EQ(r.height_m, w.height_m);
  double area = 0, top = 0;
  for (std::size_t k = 0; k < w.p.size(); ++k) area += M_PI * w.p.r[k] * w.p.r[k], top = std::max(top, w.p.y[k] + w.p.r[k]);
  EXPECT_DOUBLE_EQ(r.porosity, 1.0 - area / (w.box_width_m * top));
  EXPECT_LT(r.n_particles, 270u);
}

TEST(Trim, NoneIsTheUntrimmedDepositBitForBit) {
  World absent;
  build_sample(absent, load_scene(kPaper));
  const World none = sample_of("none");
  ASSERT_EQ(absent.p.size(), none.p.size());
  ASSERT_EQ(absent.bonds.size(), none.bonds.size());
  for (std::size_t k = 0; k < none.p.size(); ++k) {
    EXPECT_EQ(absent.p.x[k], none.p.x[k]);
    EXPECT_EQ(absent.p.y[k], none.p.y[k]);
  }
  for (std::size_t b = 0; b < none.bonds.size(); ++b) EXPECT_EQ(absent.bonds.d0[b], none.bonds.d0[b]);
  EXPECT_EQ(absent.porosity, none.porosity);
  EXPECT_EQ(absent.p.size(), 270u);
}

TEST(Trim, ABadValueIsNamedWithWhatIsAllowed) {
  try {
    load_scene(kPaper, {"sample.deposit.trim=walls"});
    ADD_FAILURE() << "no InputError";
  } catch (const granlab::InputError& e) {
    const std::string msg = e.what();
    for (const char* part : {"paper_wave.toml", "sample.deposit.trim", "\"walls\"", "allowed", "none", "top", "bulk"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << " in: " << msg;
  }
  const std::string cmd = std::string(GRANLAB_BINARY) + " wave " + kPaper + " --set sample.deposit.trim=walls >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2);
  // A folder of this process's own, so parallel or repeated runs never see each other's.
  const std::filesystem::path never =
      std::filesystem::temp_directory_path() / ("granlab_trim_test_never." + std::to_string(::getpid()));
  std::filesystem::remove_all(never);
  const std::string cmp = std::string(GRANLAB_BINARY) + " compare --no-griffith --out " + never.string() +
                          " --set sample.deposit.trim=walls >/dev/null 2>&1";
  const int cstatus = std::system(cmp.c_str());
  EXPECT_TRUE(WIFEXITED(cstatus) && WEXITSTATUS(cstatus) == 2);
  EXPECT_FALSE(std::filesystem::exists(never));  // stopped before writing
}

namespace {

struct Statics {
  double along = 0, across = 0, gauge_along = 0, gauge_across = 0;
  double reach = 0;  // farthest a turned base or grip disk's edge sits from its grip line
};

// The static tests of granlab compare (compare/static_check.cc) along and across, with
// `limit` > 0 keeping only the turned grip disks whose edge lies within `limit` of the line.
Statics statics_of(const Scene& sc, double limit = 0) {
  const World w = build_world(sc);
  const Grips g = along_grips(w, w.box_width_m);
  const UniaxialResult u = uniaxial_stiffness(w, g.bottom, g.top, w.box_width_m);
  const World t = turned_sample(w);
  const double rw = t.box_width_m;
  Grips gt = across_grips(t);
  std::vector<std::int32_t>& base = gt.bottom;
  std::vector<std::int32_t>& top = gt.top;
  double top_line = 0;
  for (int k : top) top_line = std::max(top_line, t.p.y[k] + t.p.r[k]);
  Statics s;
  auto reach = [&](int k, bool low) { return low ? t.p.y[k] - t.p.r[k] : top_line - t.p.y[k] - t.p.r[k]; };
  for (int k : base) s.reach = std::max(s.reach, reach(k, true));
  for (int k : top) s.reach = std::max(s.reach, reach(k, false));
  if (limit > 0) {
    base.erase(std::remove_if(base.begin(), base.end(), [&](int k) { return reach(k, true) > limit; }), base.end());
    top.erase(std::remove_if(top.begin(), top.end(), [&](int k) { return reach(k, false) > limit; }), top.end());
  }
  const UniaxialResult ut = uniaxial_stiffness(t, base, top, rw);  // the base held as a grip, not as a drive
  s.along = u.stiffness_Pa, s.across = ut.stiffness_Pa;
  s.gauge_along = u.gauge_stiffness_Pa, s.gauge_across = ut.gauge_stiffness_Pa;
  return s;
}

}  // namespace

// Why the untrimmed deposit read stiffer across than along statically: the turned sample's
// last 2 r column lies in the rough surface, whose few disks are scattered along it, so its
// lowest and highest disk, the base and top grip there, sit deep inside the column and
// close together (6.5 mm apart in seed 1); rigidly held, they short-circuit the sample.
// Without the surface the grips reach in far less (the cut top's last column is sparse too)
// and across reads softer than along, as the waves say. Prints the static table of the three
// samples, seeds 1-3.
TEST(Trim, TheTurnedGripsReachIntoTheRoughSurface) {
  for (int seed : {1, 2, 3}) {
    double whole_reach = 0;
    for (const char* mode : {"none", "top", "bulk"}) {
      const Scene sc = load_scene(kPaper, {std::string("sample.deposit.trim=") + mode, "sample.deposit.seed=" + std::to_string(seed)});
      const Statics s = statics_of(sc);
      if (std::string(mode) == "none") whole_reach = s.reach;
      std::printf("seed %d %-4s  grip along %.2f across %.2f GPa (%.3f)  gauge along %.2f across %.2f GPa (%.3f)  "
                  "deepest grip disk %.1f mm\n",
                  seed, mode, s.along / 1e9, s.across / 1e9, s.across / s.along, s.gauge_along / 1e9,
                  s.gauge_across / 1e9, s.gauge_across / s.gauge_along, s.reach * 1e3);
      if (std::string(mode) != "none") {
        EXPECT_LT(s.reach, std::min(0.7 * whole_reach, 5 * 2e-3)) << seed << " " << mode;
        EXPECT_LT(s.across, s.along) << seed << " " << mode;
      }
    }
  }
  const Scene sc = load_scene(kPaper);
  const Statics whole = statics_of(sc), rows = statics_of(sc, 3e-3);
  const Statics top = statics_of(load_scene(kPaper, {"sample.deposit.trim=top"}));
  EXPECT_GT(whole.reach, 5 * 2e-3);
  EXPECT_GT(whole.across, whole.along);  // the contradiction as the check found it
  // Dropping the grip disks more than 3 mm from their line does what the trim does.
  EXPECT_LT(rows.across, 0.8 * whole.across);
  EXPECT_NEAR(rows.across / top.across, 1.0, 0.1);
  std::printf("seed 1 none, turned grips within 3 mm of their lines: across %.2f GPa (gauge %.2f)\n", rows.across / 1e9,
              rows.gauge_across / 1e9);
}

// The same disks drive and then hold the turned column in the wave tests: the untrimmed
// seed 1's base disk 12.5 mm inside the rough surface's column pins the column's side and
// speeds the ringing across. Without the base disks more than 3 mm from the wall line, the
// untrimmed sample rings across as the top-trimmed one does, so the waves across were not
// slowed by the surface's mass but sped by the base.
TEST(Trim, TheTurnedBaseInTheRoughSurfaceSpeedsTheWavesAcross) {
  const Scene sc = load_scene(kPaper);
  const World t = turned_sample(build_world(sc));
  World rows = t;
  Group& base = rows.groups.at(rows.drives.at(0).group);
  std::vector<std::int32_t> kept;
  for (int k : base.members) {
    if (rows.p.y[k] - rows.p.r[k] <= 3e-3) {
      kept.push_back(k);
      continue;
    }
    rows.p.inv_m[k] = 1.0 / rows.p.m[k], rows.p.inv_I[k] = 1.0 / rows.p.I[k], rows.p.group[k] = -1;
  }
  ASSERT_LT(kept.size(), base.members.size());
  base.members = kept;
  const Scene top_sc = load_scene(kPaper, {"sample.deposit.trim=top"});
  const WaveLabResult whole = run_wave_tests(t, sc), limited = run_wave_tests(rows, sc),
                      top = run_wave_tests(turned_sample(build_world(top_sc)), top_sc);
  std::printf("across, spectrum c_l, c_s: untrimmed %.0f %.0f, its base within 3 mm of the wall line %.0f %.0f, top-trimmed "
              "%.0f %.0f m/s\n",
              whole.p.speeds.spectrum_m_s, whole.s.speeds.spectrum_m_s, limited.p.speeds.spectrum_m_s,
              limited.s.speeds.spectrum_m_s, top.p.speeds.spectrum_m_s, top.s.speeds.spectrum_m_s);
  EXPECT_GT(whole.s.speeds.spectrum_m_s, 1.15 * limited.s.speeds.spectrum_m_s);
  EXPECT_NEAR(limited.s.speeds.spectrum_m_s / top.s.speeds.spectrum_m_s, 1.0, 0.05);
  EXPECT_NEAR(limited.p.speeds.spectrum_m_s / top.p.speeds.spectrum_m_s, 1.0, 0.05);
}
