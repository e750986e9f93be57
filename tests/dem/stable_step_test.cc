// The stable step's basis-free path (large systems) against the exact dense eigenvalue on
// systems small enough for both (docs/physics.md section 5.4): forced down the new path, its
// estimate must not fall below the exact omega_max by more than the stated margin, its Ritz
// value must not exceed it, and Gershgorin's bound must be the assembled matrix's.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

// The margin docs/physics.md section 5.4 states for the basis-free estimate of omega_max.
constexpr double kMargin = 1e-6;

struct Case {
  std::string name;
  World w;
};

std::vector<Case> small_systems() {
  std::vector<Case> cases;
  cases.push_back({"square 8 x 8", square_lattice(8, 8)});
  cases.push_back({"square 20 x 25", square_lattice(20, 25)});
  cases.push_back({"hexagonal 14 x 16", hex_lattice(14, 16)});
  for (unsigned seed : {1u, 2u, 3u}) cases.push_back({"random 15 x 30, seed " + std::to_string(seed), random_lattice(seed, 15, 30)});
  // Kinematic particles (a fixed bottom row) have no dofs; broken bonds carry nothing.
  World fixed = square_lattice(16, 20);
  for (std::size_t k = 0; k < 20; ++k) fixed.p.inv_m[k] = fixed.p.inv_I[k] = 0.0;
  for (std::size_t k = 0; k < fixed.bonds.size(); k += 7) fixed.bonds.broken[k] = 1;
  cases.push_back({"square 16 x 20, fixed row, broken bonds", std::move(fixed)});
  // Radii that differ tenfold: rotations and translations far apart in frequency.
  World mixed = random_lattice(4, 10, 12);
  for (std::size_t k = 0; k < mixed.p.size(); k += 5) {
    mixed.p.m[k] *= 100.0, mixed.p.I[k] *= 100.0;
    mixed.p.inv_m[k] /= 100.0, mixed.p.inv_I[k] /= 100.0;
  }
  cases.push_back({"random 10 x 12, heavy disks", std::move(mixed)});
  return cases;
}

}  // namespace

TEST(Stability, BasisFreeEstimateIsNotBelowTheExactEigenvalue) {
  for (const Case& c : small_systems()) {
    const StableStep exact = stable_step(c.w.p, c.w.bonds);
    ASSERT_EQ(exact.method.rfind("dense", 0), 0u) << c.name;
    const StableStep bf = stable_step(c.w.p, c.w.bonds, nullptr, 0);  // forced down the new path
    EXPECT_NE(bf.method.find("without basis"), std::string::npos) << c.name;
    EXPECT_GE(bf.omega_max, exact.omega_max * (1.0 - kMargin)) << c.name;
    EXPECT_LE(bf.omega_lower, exact.omega_max * (1.0 + 1e-9)) << c.name;
    EXPECT_LE(bf.omega_max, bf.omega_gershgorin * (1.0 + 1e-12)) << c.name;
    EXPECT_NEAR(bf.omega_gershgorin / exact.omega_gershgorin, 1.0, 1e-12) << c.name;
    EXPECT_LE(bf.dt_stable_s, exact.dt_stable_s * (1.0 + kMargin)) << c.name;
  }
}

TEST(Stability, BasisFreeAgreesWithTheReorthogonalisedLanczos) {
  // Above the dense limit: both Lanczos variants on one lattice give the same omega_max.
  World w = square_lattice(30, 40);
  const StableStep full = stable_step(w.p, w.bonds);
  ASSERT_NE(full.method.find("Lanczos (150"), std::string::npos);
  const StableStep bf = stable_step(w.p, w.bonds, nullptr, 0);
  // The basis-free iteration stops once its residual is below 1e-3 of its Ritz value, so
  // both agree to that; its estimate stays above the better converged Ritz value.
  EXPECT_NEAR(bf.omega_lower / full.omega_lower, 1.0, 1e-3);
  EXPECT_NEAR(bf.omega_max / full.omega_max, 1.0, 1e-3);
  EXPECT_GE(bf.omega_max, full.omega_lower);
  EXPECT_NEAR(bf.omega_gershgorin / full.omega_gershgorin, 1.0, 1e-12);
}

TEST(Stability, SystemsUpToTheThresholdKeepTheStoredBasisPath) {
  // The threshold counts dofs (3 per particle): at it the reorthogonalised path runs, bit
  // for bit the step every scene up to it had before; one dof above, the basis-free one.
  World w = square_lattice(30, 40);
  const std::size_t dofs = 3 * w.p.size();
  const StableStep at = stable_step(w.p, w.bonds, nullptr, dofs);
  const StableStep dflt = stable_step(w.p, w.bonds);
  EXPECT_NE(at.method.find("Lanczos (150"), std::string::npos);
  EXPECT_EQ(at.omega_max, dflt.omega_max);
  EXPECT_NE(stable_step(w.p, w.bonds, nullptr, dofs - 1).method.find("without basis"), std::string::npos);
  EXPECT_GT(kBasisFreeAboveDofs, 3u * 9000u);  // the largest shipped scene, 30 x 300 disks
}

TEST(Stability, BasisFreeOnAWhollyKinematicSampleGivesNoFiniteStep) {
  // Every disk driven: the bonds exist but no dof is free, A = 0, and the step is unbounded
  // as on the assembled path (no division by a zero beta).
  World w = square_lattice(6, 7);
  for (std::size_t k = 0; k < w.p.size(); ++k) w.p.inv_m[k] = w.p.inv_I[k] = 0.0;
  const StableStep bf = stable_step(w.p, w.bonds, nullptr, 0);
  const StableStep assembled = stable_step(w.p, w.bonds);
  EXPECT_EQ(bf.omega_max, 0.0);
  EXPECT_EQ(bf.dt_stable_s, assembled.dt_stable_s);
  EXPECT_FALSE(std::isnan(bf.omega_lower));
}
