// Verification of the explicit solver against analytic wave speeds, energy conservation and
// the stability limit of central differences.
#include "continuum/explicit_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"

namespace granlab::continuum {
namespace {

// A column of length L along `axis` (0: x, 1: y) and width w, rollers on the long sides (the
// lateral displacement is held: uniaxial strain), driven at its base (coordinate 0 along the
// axis) with a step in velocity v0 along `component` and free at the far end. The front's
// arrival at a band is the first time the band velocity reaches v0 / 2; the speed is the slope
// of band position against arrival time (least squares over bands at 0.2 L .. 0.8 L).
struct Column {
  double L = 1.0, w = 0.05;
  int n_along = 100, n_across = 5;
  int axis = 1, component = 1;
  double dt_fraction = 0.5;
};

double column_front_speed(const PlaneElasticity& mat, const Column& c, double expected_speed) {
  const double W = c.axis == 1 ? c.w : c.L, H = c.axis == 1 ? c.L : c.w;
  const int nx = c.axis == 1 ? c.n_across : c.n_along, ny = c.axis == 1 ? c.n_along : c.n_across;
  const Mesh mesh = rectangle(W, H, nx, ny, Pattern::kUnionJack);
  const ElasticOperator elastic(mesh, mat);
  const int along = c.axis, across = 1 - c.axis;
  const double h = c.L / c.n_along, tol = 1e-9 * c.L;
  Boundary bc;
  VelocityDrive drive;
  drive.value_m_s = 1.0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double s = mesh.x[n][along], q = mesh.x[n][across];
    if (s < tol) {
      drive.dofs.push_back(2 * n + c.component);
      bc.fixed_dofs.push_back(2 * n + 1 - c.component);
    } else if (q < tol || q > c.w - tol) {
      bc.fixed_dofs.push_back(2 * n + 1 - c.component);  // roller: the other component held
    }
  }
  bc.drives.push_back(drive);
  ElasticDynamics op(elastic, bc, Damping{});
  std::vector<RegionProbe> bands;
  for (int k = 0; k < 7; ++k) {
    RegionProbe p;
    p.height_m = c.L * (0.2 + 0.1 * k);
    p.component = c.component;
    for (int n = 0; n < mesh.num_nodes(); ++n)
      if (std::abs(mesh.x[n][along] - p.height_m) <= 0.5 * h + tol) p.nodes.push_back(n);
    bands.push_back(p);
  }
  Vec u = Vec::Zero(mesh.num_dofs()), v = Vec::Zero(mesh.num_dofs());
  CentralDifference cd;
  RunOptions opt;
  opt.dt_s = c.dt_fraction * elastic.stable_step();
  opt.steps = static_cast<long>(1.05 * c.L / expected_speed / opt.dt_s);
  const History hist = simulate(op, cd, u, v, opt, bands);
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const auto& r = hist.region[b];
    double t_arr = NAN;
    for (std::size_t k = 1; k < r.size(); ++k)
      if (r[k] >= 0.5) {
        t_arr = hist.t_s[k - 1] + (0.5 - r[k - 1]) / (r[k] - r[k - 1]) * (hist.t_s[k] - hist.t_s[k - 1]);
        break;
      }
    EXPECT_TRUE(std::isfinite(t_arr)) << "front never reached band " << b;
    st += t_arr, sy += bands[b].height_m, stt += t_arr * t_arr, sty += t_arr * bands[b].height_m;
  }
  const double n = bands.size();
  return (n * sty - st * sy) / (n * stt - st * st);
}

const double kE = 2.92e9, kNu = 0.27, kRho = 1670.0;

// Uniaxial strain, plane strain: c_l = sqrt(E(1-nu)/(rho(1+nu)(1-2nu))), within 2% at 100
// elements over the column.
TEST(WaveSpeed, PlaneStrainPWaveMatchesCl) {
  const double cl = std::sqrt(kE * (1 - kNu) / (kRho * (1 + kNu) * (1 - 2 * kNu)));
  const double c = column_front_speed(isotropic(kE, kNu, kRho, Plane::kStrain), Column{}, cl);
  std::printf("P: measured %.2f m/s, c_l %.2f m/s, error %.3f%%\n", c, cl, 100 * (c / cl - 1));
  EXPECT_NEAR(c / cl, 1.0, 0.02);
}

// Shear step on the base, sides held vertically: c_s = sqrt(G/rho), G = E/(2(1+nu)).
TEST(WaveSpeed, PlaneStrainSWaveMatchesCs) {
  const double cs = std::sqrt(kE / (2 * (1 + kNu)) / kRho);
  Column col;
  col.component = 0;
  const double c = column_front_speed(isotropic(kE, kNu, kRho, Plane::kStrain), col, cs);
  std::printf("S: measured %.2f m/s, c_s %.2f m/s, error %.3f%%\n", c, cs, 100 * (c / cs - 1));
  EXPECT_NEAR(c / cs, 1.0, 0.02);
}

// Plane stress, laterally constrained: the modulus is E/(1-nu^2), c = sqrt(E/(rho(1-nu^2))).
TEST(WaveSpeed, PlaneStressConstrainedBar) {
  const double cb = std::sqrt(kE / (kRho * (1 - kNu * kNu)));
  const double c = column_front_speed(isotropic(kE, kNu, kRho, Plane::kStress), Column{}, cb);
  std::printf("plane stress: measured %.2f m/s, expected %.2f m/s, error %.3f%%\n", c, cb, 100 * (c / cb - 1));
  EXPECT_NEAR(c / cb, 1.0, 0.02);
}

// Orthotropic lattice law (C12 = 0): P speeds sqrt(C11/rho) along x and sqrt(C22/rho) along y.
TEST(WaveSpeed, OrthotropicAxesCarryTheirOwnSpeed) {
  const PlaneElasticity mat = orthotropic(4.0e9, 1.5e9, 0.0, 0.8e9, kRho);
  Column along_x;
  along_x.axis = 0;
  along_x.component = 0;
  const double cx = column_front_speed(mat, along_x, p_speed_x(mat));
  const double cy = column_front_speed(mat, Column{}, p_speed_y(mat));
  std::printf("orthotropic: x %.2f (%.2f), y %.2f (%.2f) m/s\n", cx, p_speed_x(mat), cy, p_speed_y(mat));
  EXPECT_NEAR(cx / p_speed_x(mat), 1.0, 0.02);
  EXPECT_NEAR(cy / p_speed_y(mat), 1.0, 0.02);
}

// The error of the measured speed shrinks as the mesh is refined (25, 50, 100 elements).
TEST(WaveSpeed, ErrorShrinksWithRefinement) {
  const double cl = std::sqrt(kE * (1 - kNu) / (kRho * (1 + kNu) * (1 - 2 * kNu)));
  double previous = INFINITY;
  for (int n : {25, 50, 100}) {
    Column col;
    col.n_along = n;
    col.n_across = 2;
    col.w = 2.0 / n;
    const double err = std::abs(column_front_speed(isotropic(kE, kNu, kRho, Plane::kStrain), col, cl) / cl - 1);
    std::printf("refinement: %d elements, error %.4f%%\n", n, 100 * err);
    EXPECT_LT(err, previous);
    previous = err;
  }
}


// A free block released from a smooth non-rigid displacement field.
struct FreeBlock {
  Mesh mesh = rectangle(1.0, 0.6, 20, 12, Pattern::kUnionJack);
  ElasticOperator elastic{mesh, isotropic(kE, kNu, kRho, Plane::kStrain)};
  Vec u0() const {
    Vec u(mesh.num_dofs());
    for (int n = 0; n < mesh.num_nodes(); ++n)
      u.segment<2>(2 * n) << 1e-4 * std::sin(M_PI * mesh.x[n].x()), 1e-4 * std::cos(M_PI * mesh.x[n].y() / 0.6);
    return u;
  }
};

// Undamped free vibration: the plain T + U has no drift (mean over the last tenth of ~15
// periods equals the mean over the first tenth within 2e-5 of E0), its bounded oscillation is
// below 1e-2 and scales as dt^2 (halving dt divides it by 4 +- 1); the discrete (shadow)
// energy is constant to 1e-10.
TEST(Energy, FreeVibrationConservesWithoutDrift) {
  FreeBlock b;
  double swing[2];
  for (int pass = 0; pass < 2; ++pass) {
    ElasticDynamics op(b.elastic, Boundary{}, Damping{});
    Vec u = b.u0(), v = Vec::Zero(b.mesh.num_dofs());
    CentralDifference cd;
    RunOptions opt;
    opt.dt_s = (pass == 0 ? 0.5 : 0.25) * b.elastic.stable_step();
    opt.steps = static_cast<long>(15 * 2.0 / 1478.0 / opt.dt_s);  // ~15 periods of the lowest P mode
    const History h = simulate(op, cd, u, v, opt, {});
    const double E0 = h.energy.front().kinetic_J + h.energy.front().strain_J;
    const std::size_t n = h.energy.size(), tenth = n / 10;
    double first = 0, last = 0, dev = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double E = h.energy[k].kinetic_J + h.energy[k].strain_J;
      if (k < tenth) first += E / tenth;
      if (k >= n - tenth) last += E / tenth;
      dev = std::max(dev, std::abs(E - E0) / E0);
    }
    swing[pass] = dev;
    std::printf("free vibration dt=%.3g s: swing %.3e, drift %.3e, ledger %.3e\n", opt.dt_s, dev, (last - first) / E0,
                h.max_ledger_error);
    EXPECT_LT(std::abs(last - first) / E0, 2e-5);
    EXPECT_LT(dev, 1e-2);
    EXPECT_LT(h.max_ledger_error, 1e-10);
  }
  EXPECT_NEAR(swing[0] / swing[1], 4.0, 1.0);
}

// A driven column (a velocity pulse at the base that stops, then the base held), with and
// without damping. The discrete ledger (shadow energy = boundary work - dissipation) balances
// to 1e-9 of the work put in at every step (1e-3 would do); the plain T + U at the end
// agrees with W - D within 2e-2 (the O(dt^2) swing of the high modes the step drive excites).
TEST(Energy, DrivenLedgerBalances) {
  const Mesh mesh = rectangle(0.04, 0.032, 40, 32, Pattern::kUnionJack);
  const ElasticOperator elastic(mesh, isotropic(kE, kNu, kRho, Plane::kStrain));
  for (Damping damping : {Damping{}, Damping{Damping::Kind::kViscous, 2e4}, Damping{Damping::Kind::kLocal, 0.3}}) {
    Boundary bc;
    VelocityDrive drive;
    drive.value_m_s = -10.0;
    drive.t_end_s = 5e-6;
    for (int n : bottom_nodes(mesh, 1e-9)) {
      drive.dofs.push_back(2 * n + 1);
      bc.fixed_dofs.push_back(2 * n);
    }
    bc.drives.push_back(drive);
    ElasticDynamics op(elastic, bc, damping);
    Vec u = Vec::Zero(mesh.num_dofs()), v = Vec::Zero(mesh.num_dofs());
    CentralDifference cd;
    RunOptions opt;
    opt.dt_s = 0.5 * elastic.stable_step();
    opt.steps = static_cast<long>(100e-6 / opt.dt_s);
    const History h = simulate(op, cd, u, v, opt, {});
    const EnergySample& e = h.energy.back();
    std::printf("driven ledger (damping %d): W %.4e D %.4e T+U %.4e J/m, max error %.3e\n", static_cast<int>(damping.kind),
                e.boundary_work_J, e.damping_J, e.kinetic_J + e.strain_J, h.max_ledger_error);
    EXPECT_GT(e.boundary_work_J, 0.0);
    if (damping.kind != Damping::Kind::kNone) {
      EXPECT_GT(e.damping_J, 0.1 * e.boundary_work_J);
    }
    EXPECT_LT(h.max_ledger_error, 1e-9);
    EXPECT_NEAR(e.kinetic_J + e.strain_J, e.boundary_work_J - e.damping_J, 2e-2 * e.boundary_work_J);
  }
}

// Above the stable step the run is stopped with UnstableError; at 0.95 of the element bound it
// stays bounded. The power estimate approaches omega_max from below, so 2 / omega_power is at
// or above the true stable step, and 1.02 times it is certainly unstable.
TEST(Stability, StepAboveStableStepIsDetected) {
  FreeBlock b;
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1e-3);
  Vec v0(b.mesh.num_dofs());
  for (int d = 0; d < v0.size(); ++d) v0[d] = g(rng);
  const double dt_power = 2.0 / b.elastic.omega_max_power(300);
  EXPECT_LE(b.elastic.stable_step(), dt_power);
  for (double dt : {1.02 * dt_power, 0.95 * b.elastic.stable_step()}) {
    ElasticDynamics op(b.elastic, Boundary{}, Damping{});
    Vec u = Vec::Zero(b.mesh.num_dofs()), v = v0;
    CentralDifference cd;
    RunOptions opt;
    opt.dt_s = dt;
    opt.steps = 3000;
    if (dt > dt_power) {
      EXPECT_THROW(simulate(op, cd, u, v, opt, {}), UnstableError);
    } else {
      const History h = simulate(op, cd, u, v, opt, {});
      const double E0 = h.energy.front().kinetic_J;
      for (const auto& e : h.energy) EXPECT_LT(e.kinetic_J + e.strain_J, 2.0 * E0);
    }
  }
}

}  // namespace
}  // namespace granlab::continuum
