// Porosity inside a measuring window (dem/porosity.h): each disk's clipped area by quadrature
// against closed forms, and the window porosity of a square array against 1 - pi/4.
#include "dem/porosity.h"
#include "core/data_dir.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dem/scene/scene_file.h"
#include "dem/labs/wave_lab.h"

namespace granlab::dem {
namespace {

// The circular segment of a disk of radius r cut off by a line at distance d from its centre.
double segment(double r, double d) { return r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d); }

TEST(Porosity, ClippedDiskAreaMatchesClosedForms) {
  const double r = 1e-3, pi_r2 = M_PI * r * r;
  const Window big{-1, 1, -1, 1};
  EXPECT_DOUBLE_EQ(disk_area_in_window(0, 0, r, big), pi_r2);               // inside
  EXPECT_EQ(disk_area_in_window(0.5, 0.5, r, {0, 0.1, 0, 0.1}) , 0.0);      // outside
  EXPECT_NEAR(disk_area_in_window(0, 0, r, {0, 1, -1, 1}) / pi_r2, 0.5, 1e-9);   // centre on an edge
  EXPECT_NEAR(disk_area_in_window(0, 0, r, {0, 1, 0, 1}) / pi_r2, 0.25, 1e-9);   // centre on a corner
  for (double d : {0.1e-3, 0.5e-3, 0.9e-3}) {
    // A horizontal edge at y = d: the segment above it; a vertical one at x = -d: all but a segment.
    EXPECT_NEAR(disk_area_in_window(0, 0, r, {-1, 1, d, 1}) / segment(r, d), 1.0, 1e-9) << d;
    EXPECT_NEAR(disk_area_in_window(0, 0, r, {-d, 1, -1, 1}) / (pi_r2 - segment(r, d)), 1.0, 1e-9) << d;
  }
  // Two edges through the disk (a slab |y| < d): the area minus both segments.
  EXPECT_NEAR(disk_area_in_window(0, 0, r, {-1, 1, -0.4e-3, 0.4e-3}) / (pi_r2 - 2 * segment(r, 0.4e-3)), 1.0, 1e-9);
}

// A square array of touching disks, spacing 2r: the solid fraction of any window made of
// whole cells is pi/4, and of a window offset by half a cell too (each cell holds quarters).
TEST(Porosity, SquareArrayWindowGivesOneMinusPiOverFour) {
  const double r = 1e-3, s = 2 * r;
  Particles p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) p.add(s * (i + 0.5), s * (j + 0.5), r, 1.0);
  EXPECT_NEAR(window_porosity(p, {2 * s, 12 * s, 3 * s, 9 * s}), 1 - M_PI / 4, 1e-9);
  EXPECT_NEAR(window_porosity(p, {2.5 * s, 12.5 * s, 3.5 * s, 9.5 * s}), 1 - M_PI / 4, 1e-9);
  EXPECT_THROW(window_porosity(p, {1, 1, 0, 1}), std::invalid_argument);
  // Slabs of whole cells from the floor: every one 1 - pi/4 (the walls' margin is whole cells too).
  const std::vector<double> prof = porosity_profile(p, 20 * s, 2 * s);
  ASSERT_EQ(prof.size(), 10u);
  for (double v : prof) EXPECT_NEAR(v, 1 - M_PI / 4, 1e-9);
}

// On the paper's deposit the bulk window leaves out the looser boundary layers, so its
// porosity is below the box-to-highest-top porosity of record, and still a packing's (above
// the densest 2D packing's 1 - pi / (2 sqrt 3) = 0.093).
TEST(Porosity, BulkPorosityOfThePaperSampleIsBelowTheBoxPorosity) {
  const WaveLabResult r = run_wave_lab(load_scene(granlab::data_path("scenes/paper_wave.toml")));
  std::printf("porosity: box %.4f, bulk %.4f\n", r.porosity, r.porosity_bulk);
  ASSERT_FALSE(r.porosity_profile.empty());
  EXPECT_GT(r.porosity_profile.back(), r.porosity_bulk);  // the rough free surface is the loosest slab
  EXPECT_LT(r.porosity_bulk, r.porosity - 0.01);
  EXPECT_GT(r.porosity_bulk, 1 - M_PI / (2 * std::sqrt(3.0)));
}

}  // namespace
}  // namespace granlab::dem
