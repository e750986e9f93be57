// Verification of the time integration over long runs: energy without drift, the plain energy
// error shrinking as dt^2, the shadow energy conserved to round-off; and the stable-step limit
// swept from both sides through the API and through the command line (exit code 3).
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "continuum/explicit_dynamics.h"
#include "core/data_dir.h"
#include "core/errors.h"

namespace granlab::continuum {
namespace {

const PlaneElasticity kMaterial = isotropic(2.92e9, 0.27, 1670.0, Plane::kStrain);

// omega_max of M^-1 K restricted to the dofs not in `constrained`, by a dense symmetric
// eigensolve of M^-1/2 K M^-1/2 (exact, for small meshes): the true stable limit 2 / omega_max.
double omega_max_exact(const ElasticOperator& elastic, const std::vector<int>& constrained = {}) {
  std::vector<char> held(elastic.num_dofs(), 0);
  for (int d : constrained) held[d] = 1;
  std::vector<int> free;
  for (int d = 0; d < elastic.num_dofs(); ++d)
    if (!held[d]) free.push_back(d);
  const Eigen::MatrixXd K(elastic.stiffness());
  const Vec& m = elastic.lumped_mass();
  Eigen::MatrixXd A(free.size(), free.size());
  for (std::size_t i = 0; i < free.size(); ++i)
    for (std::size_t j = 0; j < free.size(); ++j) A(i, j) = K(free[i], free[j]) / std::sqrt(m[free[i]] * m[free[j]]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  return std::sqrt(eig.eigenvalues().maxCoeff());
}

struct EnergyRun {
  double mean_error = 0, max_error = 0;  // |mean| and max |.| of (T + U - E_0) / E_0
  double drift = 0;                      // mean of the last tenth minus the first tenth, relative
  double shadow = 0;                     // max |H - H_0| / H_0 over every step
};

// A free 8 x 5 block (80 elements) released at rest from a smooth field. Velocity Verlet
// conserves, mode by mode, H_i = T_i + U_i (1 - (omega_i dt / 2)^2); released at rest,
// E_n - E_0 = -sum_i (omega_i dt / 2)^2 (U_i(0) - U_i(t_n)) <= 0, whose mean over many periods is
// -sum_i (omega_i dt / 2)^2 U_i(0) / 2: proportional to dt^2.
EnergyRun free_block_energy(double dt_fraction, long steps) {
  const Mesh mesh = rectangle(1.0, 0.6, 8, 5, Pattern::kUnionJack);
  const ElasticOperator elastic(mesh, kMaterial);
  ElasticDynamics op(elastic, Boundary{}, Damping{});
  Vec u(mesh.num_dofs()), v = Vec::Zero(mesh.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    u.segment<2>(2 * n) << 1e-4 * std::sin(M_PI * mesh.x[n].x()), 1e-4 * std::cos(M_PI * mesh.x[n].y() / 0.6);
  CentralDifference cd;
  RunOptions opt;
  opt.dt_s = dt_fraction * elastic.stable_step();
  opt.steps = steps;
  opt.sample_every = 5;
  const History h = simulate(op, cd, u, v, opt, {});
  EnergyRun r;
  const double E0 = h.energy.front().kinetic_J + h.energy.front().strain_J;
  const std::size_t n = h.energy.size(), tenth = n / 10;
  double first = 0, last = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double err = (h.energy[k].kinetic_J + h.energy[k].strain_J - E0) / E0;
    r.mean_error += err / n;
    r.max_error = std::max(r.max_error, std::abs(err));
    if (k < tenth) first += err / tenth;
    if (k >= n - tenth) last += err / tenth;
  }
  r.mean_error = std::abs(r.mean_error);
  r.drift = last - first;
  r.shadow = h.max_ledger_error;  // no boundary work or damping: |H - H_ref| / |H_ref|
  std::printf("dt fraction %.3f, %ld steps: plain energy error mean %.4e max %.4e, drift %+.3e, shadow %.3e\n", dt_fraction,
              steps, r.mean_error, r.max_error, r.drift, r.shadow);
  return r;
}

// 1e5 steps at 0.5 of the stable step and 2e5 at 0.25 (the same duration, ~3e3 periods of the
// lowest mode). Tolerances: the mean plain error ratio 4 within 10 %; no drift:
// the tenth-to-tenth change below 1 % of the mean error itself (a drifting integrator would
// grow it with time, a symplectic one only samples its oscillation); the shadow energy within
// 1e-9 (round-off over 1e5 steps; 1e-5 would do).
TEST(LongRun, EnergyErrorIsSecondOrderWithoutDrift) {
  const EnergyRun coarse = free_block_energy(0.5, 100000), fine = free_block_energy(0.25, 200000);
  std::printf("plain energy error ratio (dt -> dt/2): mean %.4f, max %.4f\n", coarse.mean_error / fine.mean_error,
              coarse.max_error / fine.max_error);
  EXPECT_NEAR(coarse.mean_error / fine.mean_error, 4.0, 0.4);
  EXPECT_NEAR(coarse.max_error / fine.max_error, 4.0, 0.4);
  for (const EnergyRun& r : {coarse, fine}) {
    EXPECT_GT(r.mean_error, 0.0);
    EXPECT_LT(std::abs(r.drift), 1e-2 * r.mean_error);
    EXPECT_LT(r.shadow, 1e-9);
  }
}

// The stable limit swept from both sides, relative to the exact 2 / omega_max of the free
// block (the element bound stable_step() is safe but up to ~1.4x conservative, so fractions of
// it would not straddle the real limit). Released with a random velocity, which holds every
// mode. Below: no UnstableError over 2e4 steps, and the plain energy stays under its exact
// bound: from rest in u, H_i = T_i + U_i (1 - (omega_i dt / 2)^2) gives E <= E_0 / (1 - (omega_max dt / 2)^2). Above: UnstableError (the top mode grows by
// |lambda| = 1.49 per step at 1.02).
TEST(Stability, TimeStepSweepAcrossTheExactLimit) {
  const Mesh mesh = rectangle(1.0, 0.6, 8, 5, Pattern::kUnionJack);
  const ElasticOperator elastic(mesh, kMaterial);
  const double w_max = omega_max_exact(elastic), dt_limit = 2.0 / w_max;
  std::printf("stable step: exact %.5e s, element bound %.5e s (ratio %.4f), power iteration %.5e s\n", dt_limit,
              elastic.stable_step(), dt_limit / elastic.stable_step(), 2.0 / elastic.omega_max_power(300));
  EXPECT_LE(elastic.stable_step(), dt_limit);  // Irons: the element bound is safe
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1e-3);
  Vec v0(mesh.num_dofs());
  for (int d = 0; d < v0.size(); ++d) v0[d] = g(rng);
  for (double fraction : {0.9, 0.98, 1.02, 1.1}) {
    ElasticDynamics op(elastic, Boundary{}, Damping{});
    Vec u = Vec::Zero(mesh.num_dofs()), v = v0;
    CentralDifference cd;
    RunOptions opt;
    opt.dt_s = fraction * dt_limit;
    opt.steps = 20000;
    opt.sample_every = 10;
    if (fraction > 1) {
      EXPECT_THROW(simulate(op, cd, u, v, opt, {}), UnstableError) << "fraction " << fraction;
      continue;
    }
    History h;
    ASSERT_NO_THROW(h = simulate(op, cd, u, v, opt, {})) << "fraction " << fraction;
    const double E0 = h.energy.front().kinetic_J, half = 0.5 * w_max * opt.dt_s;
    double E_max = 0;
    for (const auto& e : h.energy) E_max = std::max(E_max, e.kinetic_J + e.strain_J);
    std::printf("fraction %.2f: max plain energy %.3f E_0 (bound %.3f)\n", fraction, E_max / E0, 1 / (1 - half * half));
    EXPECT_LE(E_max, E0 / (1 - half * half));
    EXPECT_LT(h.max_ledger_error, 1e-9);
  }
}

#ifdef GRANLAB_BINARY
int run_cli(const std::string& args) {
  const std::string cmd = std::string(GRANLAB_BINARY) + " continuum " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The command line maps the unstable run to exit code 3 (docs/cli.md). The shipped P scene on an
// 8 x 12 mesh, base held (driven in y, fixed in x): dt_fraction is relative to the element
// bound, so the limit is converted with the exact omega_max of the constrained system.
TEST(Stability, CommandLineExitsWithCode3AboveTheStableStep) {
  const int nx = 8, ny = 12;
  const Mesh mesh = rectangle(0.042, 0.032, nx, ny, Pattern::kUnionJack);
  const ElasticOperator elastic(mesh, isotropic(2.92e9, 0.271, 1670.0, Plane::kStrain));
  std::vector<int> held;
  for (int n : bottom_nodes(mesh, 1e-9)) held.push_back(2 * n), held.push_back(2 * n + 1);
  const double limit_fraction = 2.0 / omega_max_exact(elastic, held) / elastic.stable_step();
  const std::string data = granlab::data_path("continuum/");
  const std::string base = data + "example_law.json " + data + "wave_p.toml --set geometry.nx=" + std::to_string(nx) +
                           " --set geometry.ny=" + std::to_string(ny) + " --set time.dt_fraction=";
  std::printf("CLI: exact limit at dt_fraction %.4f of the element bound\n", limit_fraction);
  EXPECT_EQ(run_cli(base + std::to_string(0.9 * limit_fraction)), 0);
  EXPECT_EQ(run_cli(base + std::to_string(1.1 * limit_fraction)), 3);
}
#endif

}  // namespace
}  // namespace granlab::continuum
