// The network model on regular lattices in the command's own windows (network/report.h):
// the default (bulk) window gives the lattices' closed forms (calibrate/lattice.h) for any
// lattice size, odd or even, and any rectangle clear of the sample's surface; the full
// window gives the finite sample's, short by the bonds its free edges lack (docs/physics.md
// section 10.1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "calibrate/lattice.h"
#include "dem/scene/build_world.h"
#include "dem/scene/sample.h"
#include "dem/scene/scene_file.h"
#include "dem/world.h"
#include "network/effective_elastic.h"
#include "network/report.h"

namespace granlab::network {
namespace {

// A lattice on which the rectangle's area and bond fractions missed the closed form in the
// bulk window: R 1.5 mm, surface gap 0.18 mm.
constexpr double kR = 1.5e-3, kGap = 0.18e-3, kS = 2 * kR + kGap;
// Sums over a few hundred bonds and cells, each exact to round-off: 1e-9 leaves a factor
// of about 1e5 of room and is far below the 0.3-1 % the rectangle's area used to miss by.
constexpr double kTol = 1e-9;

// Built as the scene's lattice sample is (dem/scene/sample.cc): the box as wide as the disks reach.
dem::World lattice(const char* kind, int rows, int cols) {
  dem::World w;
  dem::build_lattice(w, {granlab::enum_of<dem::LatticeKind>(kind, dem::kLatticeKindNames), rows, cols, kGap}, kR, 2650.0);
  for (std::size_t k = 0; k < w.p.size(); ++k) w.box_width_m = std::max(w.box_width_m, w.p.x[k] + w.p.r[k]);
  dem::bond_pairs_within(w, 1.5 * kGap + 1e-12);
  return w;
}

calibrate::PlaneStiffness closed_form(const char* kind, const dem::World& w) {
  const calibrate::SquareLattice l{kS, kR, w.bonds.kn[0], w.bonds.ks[0], w.bonds.kr[0]};
  return std::string(kind) == "square" ? calibrate::square_lattice_long_wave(l)
                                       : calibrate::hexagonal_lattice_long_wave(l);
}

// Each of C11, C22, C66 to kTol of itself, C12 (0 on the square lattice), C16 and C26 to
// kTol of C11.
void expect_closed_form(const Eigen::Matrix3d& C, const calibrate::PlaneStiffness& ref, const std::string& what) {
  EXPECT_NEAR(C(0, 0) / ref.C11_Pa, 1.0, kTol) << what;
  EXPECT_NEAR(C(1, 1) / ref.C22_Pa, 1.0, kTol) << what;
  EXPECT_NEAR(C(2, 2) / ref.C66_Pa, 1.0, kTol) << what;
  EXPECT_NEAR(C(0, 1), ref.C12_Pa, kTol * ref.C11_Pa) << what;
  EXPECT_NEAR(C(0, 2), 0.0, kTol * ref.C11_Pa) << what;
  EXPECT_NEAR(C(1, 2), 0.0, kTol * ref.C11_Pa) << what;
}

void expect_default_window_exact(const char* kind, int rows, int cols, double cell_area) {
  const dem::World w = lattice(kind, rows, cols);
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, sample_window(w, "bulk"), sample_window(w, "full"));
  const std::string what = std::string(kind) + " " + std::to_string(cols) + " x " + std::to_string(rows);
  ASSERT_GT(e.net.n_free, 0u) << what;
  // One unit cell and z / 2 bonds per particle that owns a cell.
  EXPECT_NEAR(e.net.area_m2, double(e.net.n_inside) * cell_area, 1e-12 * e.net.area_m2) << what;
  EXPECT_NEAR(e.net.coordination, std::string(kind) == "square" ? 4.0 : 6.0, 1e-12) << what;
  const calibrate::PlaneStiffness ref = closed_form(kind, w);
  expect_closed_form(e.exact, ref, what + " exact");
  expect_closed_form(e.ritz, ref, what + " ritz");
  expect_closed_form(e.affine, ref, what + " affine");
}

TEST(NetworkLattice, SquareLatticeDefaultWindowIsTheClosedFormForAnySize) {
  // 24 x 20 (on the rectangle: C11 -0.66 %, C22 -0.26 %, C66 -0.46 %), odd and
  // even sizes, long and wide.
  for (auto [cols, rows] : {std::pair{24, 20}, {7, 9}, {25, 21}, {13, 11}, {10, 31}, {33, 8}})
    expect_default_window_exact("square", rows, cols, kS * kS);
}

TEST(NetworkLattice, HexagonalLatticeDefaultWindowIsTheClosedFormForAnySize) {
  // On the rectangle the 24 x 20 window read C11 +0.74 %, C66 +0.17 %: the rectangle took in
  // the odd rows' first disks, whose cells the box closes; they are left out now.
  for (auto [cols, rows] : {std::pair{24, 20}, {15, 13}, {9, 11}, {20, 21}, {31, 9}})
    expect_default_window_exact("hexagonal", rows, cols, std::sqrt(3.0) / 2.0 * kS * kS);
}

TEST(NetworkLattice, AnyRectangleClearOfTheSurfaceIsTheClosedForm) {
  const dem::World sq = lattice("square", 20, 24), hex = lattice("hexagonal", 20, 24);
  const calibrate::PlaneStiffness ref_sq = closed_form("square", sq), ref_hex = closed_form("hexagonal", hex);
  // Edges anywhere against the rows and columns, on a centre line included (a closed
  // rectangle takes the centres on its edge).
  for (double f : {0.0, 0.13, 0.5, 0.77, 0.999}) {
    const dem::Window win{kR + (2 + f) * kS, kR + (17 + 0.7 * f) * kS, kR + (1.5 + f) * kS, kR + (14 + f) * kS};
    const std::string what = "offset " + std::to_string(f);
    expect_closed_form(effective_elastic(sq.p, sq.bonds, win, disks_extent(sq.p)).exact, ref_sq, "square " + what);
    expect_closed_form(effective_elastic(hex.p, hex.bonds, win, disks_extent(hex.p)).exact, ref_hex, "hex " + what);
  }
}

TEST(NetworkLattice, FullWindowFallsShortByTheMissingBondsOfTheFreeEdges) {
  // The whole sample as a body: A is the box ((cols - 1) s + 2R by (rows - 1) s + 2R), every
  // bond counts whole, and the free edges lack the bonds to the cells beyond them:
  //   C11 / k_n = rows (cols - 1) s^2 / (W H),  C22 / k_n = cols (rows - 1) s^2 / (W H),
  //   C66 / C66_closed = (rows (cols - 1) + cols (rows - 1)) s^2 / (2 W H).
  const int rows = 20, cols = 24;
  const dem::World w = lattice("square", rows, cols);
  const ElasticEstimates e = effective_elastic(w.p, w.bonds, sample_window(w, "full"), sample_window(w, "full"),
                                               SurfaceCells::kCloseByBox);
  const double W = (cols - 1) * kS + 2 * kR, H = (rows - 1) * kS + 2 * kR, s2 = kS * kS;
  EXPECT_NEAR(e.net.area_m2, W * H, 1e-12 * W * H);
  EXPECT_EQ(e.net.n_inside, std::size_t(rows * cols));
  const calibrate::PlaneStiffness ref = closed_form("square", w);
  const double r11 = rows * (cols - 1) * s2 / (W * H), r22 = cols * (rows - 1) * s2 / (W * H);
  const double r66 = (rows * (cols - 1) + cols * (rows - 1)) * s2 / (2 * W * H);
  EXPECT_NEAR(e.exact(0, 0) / ref.C11_Pa, r11, kTol);
  EXPECT_NEAR(e.exact(1, 1) / ref.C22_Pa, r22, kTol);
  EXPECT_NEAR(e.exact(2, 2) / ref.C66_Pa, r66, kTol);
  // The numbers docs/physics.md section 10.1 quotes: 3.7 %, 4.5 % and 4.1 % short.
  EXPECT_NEAR(r11, 0.9633, 1e-4);
  EXPECT_NEAR(r22, 0.9549, 1e-4);
  EXPECT_NEAR(r66, 0.9591, 1e-4);
}

// A scene file of that lattice in a directory of its own under the test's temporary one.
std::string lattice_scene() {
  std::string dir = testing::TempDir() + "network_lattice_XXXXXX";
  if (!mkdtemp(dir.data())) return "";
  const std::string path = dir + "/lattice.toml";
  std::ofstream(path) << "title = \"square lattice 24 x 20, R 1.5 mm, gap 0.18 mm\"\n"
                         "[sample]\nsource = \"lattice\"\nradius_m = 1.5e-3\ndensity_kg_m3 = 2650\n"
                         "[sample.lattice]\nkind = \"square\"\nrows = 20\ncolumns = 24\ngap_m = 0.18e-3\n"
                         "[bond]\nE_Pa = 2e10\nnu = 0.18\nalpha = 0.5\nbeta = 0.0125\n"
                         "[time]\ndt_fraction = 0.1\nduration_s = 6e-5\n";
  return path;
}

TEST(NetworkLattice, ReportOnALatticeSceneIsTheClosedForm) {
  const std::string scene = lattice_scene();
  ASSERT_FALSE(scene.empty());
  for (const char* kind : {"square", "hexagonal"})
    for (auto [cols, rows] : {std::pair{24, 20}, {25, 21}}) {
      const std::vector<std::string> sets = {std::string("sample.lattice.kind=\"") + kind + "\"",
                                             "sample.lattice.rows=" + std::to_string(rows),
                                             "sample.lattice.columns=" + std::to_string(cols)};
      const NetworkReport r = network_report(scene, sets, "bulk", false);
      const dem::World w = dem::build_world(dem::load_scene(scene, sets));
      const std::string what = std::string(kind) + " " + std::to_string(cols) + " x " + std::to_string(rows);
      expect_closed_form(r.estimates.exact, closed_form(kind, w), what);
      // The density over the same cells: the lattice's rho pi R^2 / cell area.
      const double cell = std::string(kind) == "square" ? kS * kS : std::sqrt(3.0) / 2.0 * kS * kS;
      EXPECT_NEAR(r.rho_bulk_kg_m3, 2650.0 * M_PI * kR * kR / cell, 1e-9 * r.rho_bulk_kg_m3) << what;
      const double c_l = std::sqrt(closed_form(kind, w).C22_Pa / r.rho_bulk_kg_m3);
      EXPECT_NEAR(r.json["exact"]["c_l_y_m_s"].get<double>() / c_l, 1.0, kTol) << what;
      EXPECT_DOUBLE_EQ(r.json["window_m"]["area_m2"].get<double>(), r.estimates.net.area_m2);
      // The square lattice's bulk rectangle takes in no surface disk; the hexagonal one takes
      // in the odd rows' first disks (centre 2R + gap/2 from the wall), left out.
      if (std::string(kind) == "square") EXPECT_EQ(r.json["n_on_box"].get<int>(), 0) << what;
      else EXPECT_GT(r.json["n_on_box"].get<int>(), 0) << what;
    }
}

}  // namespace
}  // namespace granlab::network
