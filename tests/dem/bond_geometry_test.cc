// Each bond's own alpha and beta drawn from a distribution (dem/bond_geometry.h): the draws'
// mean and coefficient of variation, the stiffnesses that follow each bond, the clipping to the
// physical range, the seed, and the scene's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/data_dir.h"
#include "core/errors.h"
#include "dem/bond_geometry.h"
#include "dem/bond_stiffness.h"
#include "dem/scene/build_world.h"
#include "dem/scene/scene_file.h"

using namespace granlab::dem;

namespace {

// The quick lattice scene made 60 x 60 (7080 bonds), with these overrides.
World lattice_with(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"sample.lattice.rows=60", "sample.lattice.columns=60"});
  return build_world(load_scene(granlab::data_path("scenes/quick_lattice_wave.toml"), sets));
}

struct Moments {
  double mean = 0, cv = 0;
};
Moments moments(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  for (double x : v) s += x, s2 += x * x;
  const double n = double(v.size()), m = s / n;
  return {m, std::sqrt((s2 / n - m * m) * n / (n - 1)) / m};
}

std::vector<double> betas(const World& w) {
  std::vector<double> out;
  for (std::size_t k = 0; k < w.bonds.size(); ++k)
    out.push_back(w.bonds.c0[k] / std::min(w.p.r[w.bonds.i[k]], w.p.r[w.bonds.j[k]]));
  return out;
}

}  // namespace

// The mean within 4 standard errors of the scene's, the cv within 8 % of the scene's.
TEST(BondGeometry, EachDistributionHasItsMeanAndSpread) {
  for (const char* kind : {"uniform", "lognormal", "weibull"}) {
    const World w = lattice_with({"bond.beta=0.1", std::string("bond.beta_distribution=\"") + kind + "\"",
                                  "bond.beta_cv=0.25"});
    const Moments m = moments(betas(w));
    const double se = 0.25 * 0.1 / std::sqrt(double(w.bonds.size()));
    EXPECT_NEAR(m.mean, 0.1, 4 * se) << kind;
    EXPECT_NEAR(m.cv, 0.25, 0.02) << kind;
  }
}

TEST(BondGeometry, StiffnessesFollowEachBondsOwnGeometry) {
  const World w = lattice_with({"bond.beta=0.1", "bond.beta_distribution=\"lognormal\"", "bond.beta_cv=0.5",
                                "bond.alpha_distribution=\"uniform\"", "bond.alpha_cv=0.1"});
  const Bonds& b = w.bonds;
  for (std::size_t k = 0; k < b.size(); k += 97) {
    const BondStiffness s = bond_stiffness({w.p.r[b.i[k]], w.p.r[b.j[k]], b.d0[k], b.b[k], b.c[k]}, w.material.E_Pa,
                                           w.material.nu);
    EXPECT_EQ(b.kn[k], s.kn) << k;
    EXPECT_EQ(b.ks[k], s.ks) << k;
    EXPECT_EQ(b.kr[k], s.kr) << k;
    EXPECT_EQ(b.c[k], b.c0[k]);
  }
  EXPECT_GT(moments(std::vector<double>(b.kn.begin(), b.kn.end())).cv, 0.01);  // they do differ
}

TEST(BondGeometry, DrawsBeyondTheBondAreClippedInsideIt) {
  const World w = lattice_with({"bond.alpha=0.5", "bond.beta=0.4", "bond.beta_distribution=\"lognormal\"",
                                "bond.beta_cv=0.6"});
  std::size_t at_edge = 0;
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    EXPECT_LE(w.bonds.c[k], 0.99 * w.bonds.b[k] * (1 + 1e-15)) << k;
    at_edge += w.bonds.c[k] >= 0.99 * w.bonds.b[k] * (1 - 1e-15);
  }
  EXPECT_GT(at_edge, 50u);  // P(beta > 0.495) is about 0.3 at this spread
}

TEST(BondGeometry, NoSpreadIsTheUniformSampleBitForBit) {
  const World plain = lattice_with({"bond.beta=0.1"});
  const World zero = lattice_with({"bond.beta=0.1", "bond.beta_distribution=\"weibull\"", "bond.beta_cv=0"});
  EXPECT_EQ(plain.bonds.c, zero.bonds.c);
  EXPECT_EQ(plain.bonds.kn, zero.bonds.kn);
}

// The seed decides the draws; spreading alpha as well leaves the betas drawn as they were.
TEST(BondGeometry, TheSeedDecidesAndTheTwoSpreadsAreIndependent) {
  const std::vector<std::string> beta = {"bond.beta=0.05", "bond.beta_distribution=\"lognormal\"", "bond.beta_cv=0.3"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> s = beta;
    s.insert(s.end(), more.begin(), more.end());
    return betas(lattice_with(s));
  };
  EXPECT_EQ(with({}), with({}));
  EXPECT_NE(with({}), with({"bond.geometry_seed=2"}));
  EXPECT_EQ(with({}), with({"bond.alpha_distribution=\"uniform\"", "bond.alpha_cv=0.05"}));
}

TEST(BondGeometry, ASpreadWithoutADistributionOrAnUnknownOneIsNamed) {
  const std::string scene = granlab::data_path("scenes/quick_lattice_wave.toml");
  try {
    load_scene(scene, {"bond.beta_cv=0.2"});
    ADD_FAILURE() << "no InputError";
  } catch (const granlab::InputError& e) {
    for (const char* part : {"bond.beta_cv", "bond.beta_distribution", "lognormal"})
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  try {
    load_scene(scene, {"bond.alpha_distribution=\"gauss\""});
    ADD_FAILURE() << "no InputError";
  } catch (const granlab::InputError& e) {
    for (const char* part : {"alpha_distribution", "gauss", "weibull"})
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}
