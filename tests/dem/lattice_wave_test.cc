// Long-wave P and S speeds of a regular square lattice against the analytic values that
// follow from the bond stiffnesses.
//
// Spacing s = 2R + gap, bonds along x and y, particle mass m.
//  - P along x: rows move alike, vertical bonds carry nothing, so each row is a chain of
//    springs K_n: c_P = s sqrt(K_n / m) (C11 = K_n per unit thickness).
//  - S (u_y varying along x, rotations phi): a horizontal bond shears by
//    u_s = 2R (gamma - phi) with gamma = du_y/dx, a vertical bond by u_s = -R (phi_r + phi_r+1)
//    and rolls by phi_r+1 - phi_r. At long wavelength the rotations relax (the optical
//    rotation modes are far faster): per particle the energy K_s (2R)^2 [(gamma - phi)^2
//    + phi^2] / 2 is least at phi = gamma / 2, leaving K_s R^2 gamma^2, so
//    c_S = R sqrt(2 K_s / m) and C66 = 2 K_s R^2 / s^2.
// P is measured from the period of the fundamental free-free standing wave
// u = A cos(k x), k = pi / (N s), whose discrete dispersion is below 1e-4 here; S from the
// travel of a front (see that test).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

// x0, y0: the undisplaced lattice positions.
double standing_wave_period(World& w, const std::vector<double>& x0, const std::vector<double>& y0, int component,
                            double k, std::size_t max_steps, double fraction) {
  const StableStep st = stable_step(w.p, w.bonds);
  RunOptions o;
  o.dt_s = fraction * st.dt_stable_s;
  o.steps = 1;
  std::vector<double> t, a;
  double xmin = *std::min_element(x0.begin(), x0.end());
  auto amplitude = [&] {
    double s = 0;
    for (std::size_t i = 0; i < w.p.size(); ++i) {
      const double u = component == 0 ? w.p.x[i] - x0[i] : w.p.y[i] - y0[i];
      s += u * std::cos(k * (x0[i] - xmin + 0.5 * (w.bonds.d0[0])));
    }
    return s;
  };
  std::vector<double> downs;
  double prev = amplitude();
  for (std::size_t n = 1; n <= max_steps && downs.size() < 4; ++n) {
    run(w, o, st);
    const double cur = amplitude();
    if ((prev > 0) != (cur > 0)) downs.push_back((double(n) - 1 + prev / (prev - cur)) * o.dt_s);
    prev = cur;
  }
  EXPECT_GE(downs.size(), 3u);
  if (downs.size() < 2) return 0.0;
  // Successive zero crossings are half a period apart.
  return 2.0 * (downs.back() - downs.front()) / double(downs.size() - 1);
}

}  // namespace

TEST(LatticeWaves, PSpeedAlongXIsSpacingTimesSqrtKnOverM) {
  const int M = 4, N = 120;
  World w = square_lattice(M, N);
  const double s = w.bonds.d0[0], kn = w.bonds.kn[0], m = w.p.m[0];
  const double c_p = s * std::sqrt(kn / m), k = M_PI / (N * s);
  const double A = 1e-7;
  const double xmin = w.p.x[0];
  const std::vector<double> x0 = w.p.x, y0 = w.p.y;
  for (std::size_t i = 0; i < w.p.size(); ++i) w.p.x[i] += A * std::cos(k * (w.p.x[i] - xmin + 0.5 * s));
  const double T = standing_wave_period(w, x0, y0, 0, k, 200000, 0.5);
  // Discrete dispersion sin(ks/2)/(ks/2) - 1 = -3e-5 and Verlet's shift are far below 0.1 %.
  EXPECT_NEAR(2 * M_PI / (k * T) / c_p, 1.0, 1e-3);
}

TEST(LatticeWaves, SFrontTravelsAtTheRelaxedRotationShearSpeed) {
  // A standing shear wave along a strip would bend it (the strip's free faces make its
  // lowest transverse mode flexural), so the S speed is measured as a front: the bottom row
  // of a wide block starts moving sideways at v0 and keeps going; the half-height of the
  // step passes each row at h / c_S (the centre of a weakly dispersed step travels at the
  // long-wave speed). Rows are averaged over the central columns, which edge waves do not
  // reach before the front has crossed the block.
  const int M = 30, N = 300;
  World w = square_lattice(M, N);
  const double s = w.bonds.d0[0], R = w.p.r[0], m = w.p.m[0], ks = w.bonds.ks[0];
  const double c_s = R * std::sqrt(2.0 * ks / m);  // infinite lattice, rotations relaxed
  Group base{"base", {}};
  for (int c = 0; c < N; ++c) base.members.push_back(c);  // row 0
  w.groups.push_back(base);
  const double v0 = 1e-3;
  w.drives.push_back({0, v0, 0.0});
  const StableStep st = stable_step(w.p, w.bonds);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = std::size_t(1.2 * (M - 1) * s / c_s / o.dt_s);
  for (int r = 0; r < M; ++r) {
    std::vector<std::int32_t> row;
    for (int c = N / 2 - 30; c < N / 2 + 30; ++c) row.push_back(r * N + c);
    o.region_probe.regions.push_back(row);
  }
  o.region_probe.component = 0;
  const RunResult res = run(w, o, st);
  // Half-step crossing per row, linear interpolation; rows 4..M-4 (away from the drive and
  // from the free top, whose reflection doubles the velocity).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int r = 4; r <= M - 4; ++r) {
    const auto& v = res.region_velocity[r];
    for (std::size_t k = 1; k < v.size(); ++k)
      if (v[k - 1] < 0.5 * v0 && v[k] >= 0.5 * v0) {
        const double t = res.time_s[k - 1] + (res.time_s[k] - res.time_s[k - 1]) * (0.5 * v0 - v[k - 1]) / (v[k] - v[k - 1]);
        const double h = r * s;
        sx += t;
        sy += h;
        sxx += t * t;
        sxy += t * h;
        ++n;
        break;
      }
  }
  ASSERT_GE(n, 20);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  // The front of a lattice wave is dispersed over a few spacings; 2 % allows for it.
  EXPECT_NEAR(slope / c_s, 1.0, 0.02);
}
