// The event-driven static path for quasi-static loading of a bonded network.
//
// Linearised at the bonding configuration the network is K u = f with
//     K = sum_bonds K_n g_n g_n^T + K_s g_s g_s^T + K_r g_r g_r^T
// over the dofs (x, y, phi) of every particle, g the gradients of u_n, u_s, dpsi
// (dem/stable_step.h). A fixed group has u = 0; a driven group is displaced by lambda (ux, uy)
// without rotating (Dirichlet); the rest is solved with CHOLMOD's sparse Cholesky factor, kept
// current through the events by low-rank updates (dem/static/static_factor.h).
// Up to the next crack growth everything is linear in lambda, and every law of
// dem/crack_growth.h has K_eff homogeneous of degree one in the deformation, so bond k first
// meets the criterion at the load factor
//     lambda_k = K_Ic / K_eff_k(unit solution).
// The event loop raises lambda to min_k lambda_k, applies the law to the bonds that meet the
// criterion at that deformation (growth or break), solves again and repeats: displacement
// control, so a cascade runs at fixed lambda.
#pragma once
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "dem/crack_growth.h"
#include "dem/static/static_factor.h"
#include "dem/world.h"

namespace granlab::dem {

struct LinearSolution {
  Eigen::VectorXd u;            // 3 dofs per particle (x, y, phi) for a unit load
  double reaction_x_N_m = 0;    // force the loading applies to the driven group, per unit load
  double reaction_y_N_m = 0;
  bool ok = false;              // false: the network is singular (a loose cluster)
};
LinearSolution solve_linear(const Particles& p, const Bonds& b, const StaticLoading& load);

// The bond's deformation under the linear solution u (per unit load).
BondStrain linear_bond_strain(const Particles& p, const Bonds& b, std::size_t k, const Eigen::VectorXd& u);

struct StaticEvent {
  double load = 0;               // lambda (m of driven displacement)
  double reaction_y_N_m = 0;     // force on the driven group just before the update
  std::size_t bond = 0;
  GrowthKind kind = GrowthKind::None;
};

struct StaticOptions {
  bool stop_at_first_break = true;
  std::size_t max_events = 100000;
  // Without stop_at_first_break: stop when the reaction falls below this fraction of its peak.
  double failure_fraction = 0.05;
};

struct StaticResult {
  std::vector<StaticEvent> events;
  CrackLog log;
  double first_break_load = 0, first_break_reaction_N_m = 0;  // 0 when nothing broke
  double peak_reaction_N_m = 0;
  double intact_reaction_per_load = 0;  // the first solve's stiffness (N/m per m)
  std::size_t solves = 0;
  bool failed = false;                  // reached the failure fraction or a singular network
};

// Runs the event loop on w (its bonds grow and break). `analysis`, when given, must be of w's
// geometry and this loading (a sweep analyses once and shares it); otherwise one is made.
// `ws`, when given, is the memory the factor works in (a sweep keeps one per thread).
StaticResult run_static_events(World& w, const StaticLoading& load, const CrackLaw& law, const StaticOptions& opt,
                               const StaticAnalysis* analysis = nullptr, StaticWorkspace* ws = nullptr);

}  // namespace granlab::dem
