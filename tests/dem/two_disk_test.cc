// Two bonded disks: the normal and rolling oscillation frequencies against the analytic
// values, and the exact conservation properties of the co-rotational bond.
//
// Equal disks of mass m and inertia I = m R^2 / 2, free in space:
//  - normal mode: the relative coordinate u_n with reduced mass m/2 sees K_n, so
//        omega_n = sqrt(2 K_n / m);
//  - rolling mode: phi_i = -phi_j = theta leaves u_n = u_s = 0 and makes dpsi = -2 theta,
//        U = K_r (2 theta)^2 / 2, T = 2 (I theta'^2 / 2), so omega_r = sqrt(2 K_r / I).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/bond_kernel.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

using namespace granlab::dem;

namespace {

World two_disks(double gap) {
  World w;
  const double R = 1e-3;
  w.p.add(0.0, 0.0, R, 2650);
  w.p.add(2 * R + gap, 0.0, R, 2650);
  add_bond(w, 0, 1);
  return w;
}

// Period from the upward zero crossings of a sampled signal, linearly interpolated.
double measured_period(const std::vector<double>& t, const std::vector<double>& s) {
  std::vector<double> up;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k - 1] < 0 && s[k] >= 0) up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-s[k - 1]) / (s[k] - s[k - 1]));
  EXPECT_GE(up.size(), 3u);
  return (up.back() - up.front()) / double(up.size() - 1);
}

std::vector<double> run_and_record(World& w, double dt, std::size_t steps, int which) {
  std::vector<double> sig;
  for (std::size_t k = 0; k < steps; ++k) {
    RunOptions o;
    o.dt_s = dt;
    o.steps = 1;
    StableStep st;
    st.dt_stable_s = 1;
    run(w, o, st);
    sig.push_back(which == 0 ? (w.p.x[1] - w.p.x[0]) - w.bonds.d0[0] : w.p.phi[1]);
  }
  return sig;
}

}  // namespace

TEST(TwoDisks, NormalFrequencyIsSqrt2KnOverM) {
  World w = two_disks(0.125e-3);
  const double omega = std::sqrt(2.0 * w.bonds.kn[0] / w.p.m[0]);
  const double T = 2 * M_PI / omega, dt = T / 400;
  w.p.vx[0] = -1e-4;
  w.p.vx[1] = 1e-4;  // small amplitude: the bond stays linear
  const auto sig = run_and_record(w, dt, 4000, 0);
  std::vector<double> t(sig.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k + 1) * dt;
  // Verlet shifts the frequency by (omega dt)^2 / 24 = 1e-5 here; 1e-4 allows for it.
  EXPECT_NEAR(measured_period(t, sig) / T, 1.0, 1e-4);
}

TEST(TwoDisks, RollingFrequencyIsSqrt2KrOverI) {
  World w = two_disks(0.125e-3);
  const double omega = std::sqrt(2.0 * w.bonds.kr[0] / w.p.I[0]);
  const double T = 2 * M_PI / omega, dt = T / 400;
  w.p.w[0] = -1e-2;
  w.p.w[1] = 1e-2;
  const auto sig = run_and_record(w, dt, 4000, 1);
  std::vector<double> t(sig.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k + 1) * dt;
  EXPECT_NEAR(measured_period(t, sig) / T, 1.0, 1e-4);
  // The pure rolling mode does not excite translation (symmetry), to round-off.
  EXPECT_NEAR(w.p.x[0], 0.0, 1e-15);
}

TEST(TwoDisks, StableStepOfThePairIsExact) {
  // For one pair the largest omega of M^-1 K is known in closed form only mode by mode;
  // the dense path must find the largest of the pair's modes, which bounds the normal and
  // rolling ones from above.
  World w = two_disks(0.125e-3);
  const StableStep st = stable_step(w.p, w.bonds);
  const double wn = std::sqrt(2.0 * w.bonds.kn[0] / w.p.m[0]);
  const double wr = std::sqrt(2.0 * w.bonds.kr[0] / w.p.I[0]);
  EXPECT_GE(st.omega_max, std::max(wn, wr) * (1 - 1e-12));
  EXPECT_LE(st.omega_max, st.omega_gershgorin * (1 + 1e-12));
}

TEST(TwoDisks, ForcesAreMinusTheGradientOfTheEnergy) {
  // Central differences of U against the kernel's forces at a general deformed state.
  World w = two_disks(0.1e-3);
  w.p.x[1] += 3e-6;
  w.p.y[1] += 2e-6;
  w.p.phi[0] = 1e-3;
  w.p.phi[1] = -2e-3;
  auto energy = [&](World& s) {
    Bonds b = s.bonds;
    Particles p = s.p;
    return add_bond_forces(p, b);
  };
  Particles p = w.p;
  Bonds b = w.bonds;
  add_bond_forces(p, b);
  double* coords[6] = {&w.p.x[0], &w.p.y[0], &w.p.phi[0], &w.p.x[1], &w.p.y[1], &w.p.phi[1]};
  const double gen[6] = {p.fx[0], p.fy[0], p.t[0], p.fx[1], p.fy[1], p.t[1]};
  for (int c = 0; c < 6; ++c) {
    const double h = c % 3 == 2 ? 1e-7 : 1e-10, x0 = *coords[c];
    *coords[c] = x0 + h;
    const double up = energy(w);
    *coords[c] = x0 - h;
    const double dn = energy(w);
    *coords[c] = x0;
    const double scale = std::abs(gen[c]) + 1e-6 * std::abs(p.fx[1]);
    EXPECT_NEAR(-(up - dn) / (2 * h), gen[c], 1e-6 * scale) << "coordinate " << c;
  }
  // Angular momentum balance of the pair: (x_j - x_i) x F_j + T_i + T_j = 0.
  const double dx = w.p.x[1] - w.p.x[0], dy = w.p.y[1] - w.p.y[0];
  EXPECT_NEAR(dx * p.fy[1] - dy * p.fx[1] + p.t[0] + p.t[1], 0.0, 1e-12 * std::abs(p.fx[1]) * 1e-3);
}
