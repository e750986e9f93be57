// Quasi-static uniaxial stiffness between grips (dem/labs/uniaxial.h) against the square
// lattice's analytic C22 = k_n (calibrate/lattice.h: each column is a chain of rows - 1
// bonds in series and the horizontal bonds neither stretch nor shear under uniform stretch).
#include <gtest/gtest.h>

#include "dem/labs/griffith.h"
#include "dem/labs/uniaxial.h"

using namespace granlab::dem;

namespace {

UniaxialResult grip_test(const GriffithSpec& s) {
  const World w = build_tensile_sample(s);
  return uniaxial_stiffness(w, w.groups.at(w.group_index("bottom")).members,
                            w.groups.at(w.group_index("top")).members, width_m(s));
}

double vertical_kn(const GriffithSpec& s) {
  const World w = build_tensile_sample(s);
  return w.bonds.kn[find_bond(w, 0, s.columns)];
}

}  // namespace

TEST(Uniaxial, SquareArrayStiffnessIsTheBondNormalStiffness) {
  const GriffithSpec s = paper_spec();
  const UniaxialResult r = grip_test(s);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.grip_height_m, (s.rows - 1) * spacing_m(s), 1e-12);
  EXPECT_EQ(r.n_bottom, std::size_t(s.columns));
  EXPECT_NEAR(r.stiffness_Pa / vertical_kn(s), 1.0, 1e-9);
  // Uniform strain in the columns: the gauge between the quarter-height rows reads the same.
  // (8 rows: the bands are rows 2 and 5 from the bottom, 3 spacings apart.)
  EXPECT_NEAR(r.gauge_length_m, 3 * spacing_m(s), 1e-12);
  EXPECT_NEAR(r.gauge_stiffness_Pa / vertical_kn(s), 1.0, 1e-9);
}

TEST(Uniaxial, StiffnessIsAMaterialPropertyNotOfTheSampleSize) {
  GriffithSpec s = paper_spec();
  s.rows = 4, s.columns = 11;
  const double short_wide = grip_test(s).stiffness_Pa;
  s.rows = 17, s.columns = 5;
  const double tall_narrow = grip_test(s).stiffness_Pa;
  EXPECT_NEAR(tall_narrow / short_wide, 1.0, 1e-9);
}

TEST(Uniaxial, SeveredBondsSoftenTheSample) {
  const GriffithSpec s = paper_spec();
  World w = build_tensile_sample(s);
  sever(w, crack_bonds(w, s, CrackSet::Flat, 15));
  const UniaxialResult r = uniaxial_stiffness(w, w.groups.at(w.group_index("bottom")).members,
                                              w.groups.at(w.group_index("top")).members, width_m(s));
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.stiffness_Pa, 0.95 * vertical_kn(s));
  EXPECT_GT(r.stiffness_Pa, 0.5 * vertical_kn(s));
}

TEST(Uniaxial, TopLayerIsTheHighestDiskOfEachColumn) {
  Particles p;
  p.add(0.5, 1.0, 0.1, 1000);  // column 0
  p.add(0.6, 2.0, 0.1, 1000);  // column 0, higher
  p.add(1.5, 0.5, 0.1, 1000);  // column 1
  p.add(2.5, 9.0, 0.1, 1000);  // column 2, excluded
  const auto top = top_layer(p, 0.0, 3.0, 3, {3});
  ASSERT_EQ(top.size(), 2u);
  EXPECT_EQ(top[0], 1);
  EXPECT_EQ(top[1], 2);
}
