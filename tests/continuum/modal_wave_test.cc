// Verification: plane-strain P and S speeds from the period of a standing wave in a long
// strip (modal_wave.h), against c_l = sqrt(E(1-nu)/(rho(1+nu)(1-2nu))) and c_s = sqrt(G/rho),
// and the second-order convergence of the error with the mesh.
#include "continuum/modal_wave.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "continuum/bench.h"

namespace granlab::continuum {
namespace {

const double kE = 2.92e9, kNu = 0.27, kRho = 1670.0;
const PlaneElasticity kMaterial = isotropic(kE, kNu, kRho, Plane::kStrain);

ModalWaveResult measure(WaveKind kind, int epw, Pattern pattern = Pattern::kUnionJack) {
  ModalWaveOptions o;
  o.kind = kind;
  o.elements_per_wavelength = epw;
  o.pattern = pattern;
  const ModalWaveResult r = modal_wave_speed(kMaterial, o);
  std::printf("%s %-10s %3d el/wavelength: c %.3f m/s against %.3f, error %+.4f%% (%ld steps)\n",
              kind == WaveKind::kP ? "P" : "S", pattern == Pattern::kUnionJack ? "union-jack" : "crossed", epw,
              r.speed_m_s, r.expected_m_s, 100 * r.relative_error, r.steps);
  return r;
}

// The analytic speeds themselves (the law's constants, not the solver's).
TEST(ModalWave, ExpectedSpeedsAreThePlaneStrainFormulas) {
  const double cl = std::sqrt(kE * (1 - kNu) / (kRho * (1 + kNu) * (1 - 2 * kNu)));
  const double cs = std::sqrt(kE / (2 * (1 + kNu)) / kRho);
  EXPECT_NEAR(p_speed_y(kMaterial) / cl, 1.0, 1e-14);
  EXPECT_NEAR(s_speed(kMaterial) / cs, 1.0, 1e-14);
}

// At 20 elements per wavelength the dispersion estimate is (kh)^2 / 24 = 0.41 %; the test
// allows 1 %. Both patterns, P and S.
TEST(ModalWave, PAndSSpeedsWithinOnePercentAt20ElementsPerWavelength) {
  for (Pattern pattern : {Pattern::kUnionJack, Pattern::kCrossed}) {
    for (WaveKind kind : {WaveKind::kP, WaveKind::kS}) {
      const ModalWaveResult r = measure(kind, 20, pattern);
      EXPECT_LT(std::abs(r.relative_error), 0.01);
    }
  }
}

// Second order: halving h divides the error by 4; accepted between 3 and 5 (the time-step
// term, which also scales as h^2 at a fixed step fraction, and O(h^4) terms move it a little).
TEST(ModalWave, ErrorFallsAtSecondOrder) {
  for (WaveKind kind : {WaveKind::kP, WaveKind::kS}) {
    const double e20 = measure(kind, 20).relative_error, e40 = measure(kind, 40).relative_error,
                 e80 = measure(kind, 80).relative_error;
    std::printf("%s: ratio 20->40 %.3f, 40->80 %.3f\n", kind == WaveKind::kP ? "P" : "S", e20 / e40, e40 / e80);
    EXPECT_GT(e20 / e40, 3.0);
    EXPECT_LT(e20 / e40, 5.0);
    EXPECT_GT(e40 / e80, 3.0);
    EXPECT_LT(e40 / e80, 5.0);
  }
}

}  // namespace
}  // namespace granlab::continuum
