#include "dem/static/static_network.h"

#include "core/interrupt.h"
#include "dem/bond_kernel.h"
#include "dem/linear_stiffness.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>

namespace granlab::dem {

namespace {

double dot6(const double* g, const int* dof, const Eigen::VectorXd& u) {
  double s = 0;
  for (int a = 0; a < 6; ++a) s += g[a] * u[dof[a]];
  return s;
}

// Reaction: the force the loading applies to the driven particles, (K u) on their dofs.
void add_reaction(const Particles& p, const Bonds& b, const StaticLoading& load, LinearSolution& sol) {
  const int n = int(p.size());
  std::vector<char> is_driven(std::size_t(n), 0);
  for (int k : load.driven) is_driven[k] = 1;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const bool di = is_driven[b.i[k]], dj = is_driven[b.j[k]];
    if (!di && !dj) continue;
    const BondGradients G = bond_gradients(p, b, k);
    const double fn = b.kn[k] * dot6(G.gn, G.dof, sol.u), fs = b.ks[k] * dot6(G.gs, G.dof, sol.u),
                 fr = b.kr[k] * dot6(G.gr, G.dof, sol.u);
    for (int a : {0, 3}) {
      if ((a == 0 && !di) || (a == 3 && !dj)) continue;
      sol.reaction_x_N_m += fn * G.gn[a] + fs * G.gs[a] + fr * G.gr[a];
      sol.reaction_y_N_m += fn * G.gn[a + 1] + fs * G.gs[a + 1] + fr * G.gr[a + 1];
    }
  }
}

}  // namespace

BondStrain linear_bond_strain(const Particles& p, const Bonds& b, std::size_t k, const Eigen::VectorXd& u) {
  const BondGradients G = bond_gradients(p, b, k);
  return {dot6(G.gn, G.dof, u), dot6(G.gs, G.dof, u), dot6(G.gr, G.dof, u)};
}

LinearSolution solve_linear(const Particles& p, const Bonds& b, const StaticLoading& load) {
  const StaticAnalysis analysis(p, b, load);
  StaticFactor factor(analysis, p, b, load);
  LinearSolution sol;
  if (!factor.ok()) {
    sol.u = Eigen::VectorXd::Zero(Eigen::Index(3 * p.size()));
    return sol;
  }
  sol.u = factor.solve(p, b);
  add_reaction(p, b, load, sol);
  sol.ok = true;
  return sol;
}

StaticResult run_static_events(World& w, const StaticLoading& load, const CrackLaw& law, const StaticOptions& opt,
                               const StaticAnalysis* analysis, StaticWorkspace* ws) {
  StaticResult res;
  std::unique_ptr<StaticAnalysis> own;
  if (!analysis) {
    own = std::make_unique<StaticAnalysis>(w.p, w.bonds, load);
    analysis = own.get();
  }
  StaticFactor factor(*analysis, w.p, w.bonds, load, ws);
  const double K_Ic = w.material.K_Ic_Pa_sqrt_m;
  double lambda = 0;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lam(w.bonds.size());
  while (res.events.size() < opt.max_events) {
    if (interrupt::pending())  // SIGINT or SIGTERM: stop between solves (core/interrupt.h)
      interrupt::raise_pending(("static event " + std::to_string(res.events.size())).c_str());
    if (!factor.ok()) {  // a loose cluster
      res.failed = true;
      break;
    }
    LinearSolution sol;
    sol.u = factor.solve(w.p, w.bonds);
    add_reaction(w.p, w.bonds, load, sol);
    ++res.solves;
    if (res.solves == 1) res.intact_reaction_per_load = sol.reaction_y_N_m;
    double lam_min = inf;
    for (std::size_t k = 0; k < w.bonds.size(); ++k) {
      lam[k] = inf;
      if (w.bonds.broken[k]) continue;
      const TipState t = tip_state(bond_geometry(w, k), w.material, linear_bond_strain(w.p, w.bonds, k, sol.u), law);
      if (t.K_eff > 0) lam[k] = K_Ic / t.K_eff;
      lam_min = std::min(lam_min, lam[k]);
    }
    if (!std::isfinite(lam_min)) {
      res.failed = true;
      break;
    }
    lambda = std::max(lambda, lam_min);
    const double reaction = lambda * sol.reaction_y_N_m;
    res.peak_reaction_N_m = std::max(res.peak_reaction_N_m, reaction);
    if (!opt.stop_at_first_break && reaction < opt.failure_fraction * res.peak_reaction_N_m) {
      res.failed = true;
      break;
    }
    // Every bond that meets the criterion at this load is updated at this deformation.
    bool broke = false;
    for (std::size_t k = 0; k < w.bonds.size(); ++k) {
      if (!(lam[k] <= lambda * (1 + 1e-9))) continue;
      // A hair above lambda_k, so that rounding cannot leave the critical bond unchanged.
      const double scale = std::max(lambda, lam[k]) * (1 + 1e-10);
      BondStrain s = linear_bond_strain(w.p, w.bonds, k, sol.u);
      s.u_n *= scale;
      s.u_s *= scale;
      s.dpsi *= scale;
      double released = 0;
      const double kn0 = w.bonds.kn[k], ks0 = w.bonds.ks[k], kr0 = w.bonds.kr[k];
      const GrowthOutcome g = evolve_bond(w, k, s, law, lambda, released, &res.log);
      if (g.kind == GrowthKind::None) continue;
      factor.change_bond(w.p, w.bonds, k, kn0, ks0, kr0);
      res.events.push_back({lambda, reaction, k, g.kind});
      if (g.kind == GrowthKind::Broke && !broke) {
        broke = true;
        if (res.first_break_load == 0) {
          res.first_break_load = lambda;
          res.first_break_reaction_N_m = reaction;
        }
      }
    }
    if (broke && opt.stop_at_first_break) break;
  }
  return res;
}

}  // namespace granlab::dem
