#include "continuum/explicit_dynamics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/interrupt.h"

namespace granlab::continuum {

ElasticDynamics::ElasticDynamics(const ElasticOperator& elastic, Boundary boundary, Damping damping)
    : elastic_(elastic), boundary_(std::move(boundary)), damping_(damping),
      constrained_(elastic.num_dofs(), 0), f_int_(Vec::Zero(elastic.num_dofs())), f_damp_(Vec::Zero(elastic.num_dofs())),
      f_int_prev_(Vec::Zero(elastic.num_dofs())), f_damp_prev_(Vec::Zero(elastic.num_dofs())) {
  auto mark = [&](int d) {
    if (d < 0 || d >= elastic_.num_dofs()) throw InputError("boundary: dof " + std::to_string(d) + " out of range");
    constrained_[d] = 1;
  };
  for (int d : boundary_.fixed_dofs) mark(d);
  for (const auto& drive : boundary_.drives)
    for (int d : drive.dofs) {
      mark(d);
      driven_.push_back(d);
    }
  std::sort(driven_.begin(), driven_.end());
  driven_.erase(std::unique(driven_.begin(), driven_.end()), driven_.end());
  for (int d = 0; d < elastic_.num_dofs(); ++d)
    if (constrained_[d]) constrained_list_.push_back(d);
}

// One pass for a on all dofs, then the constrained ones zeroed from their list (the same
// values as a masked pass). Without damping f_damp stays zero in both buffers, and the
// sum f_int + 0 is still formed (it turns -0 into +0, as the general path does).
void ElasticDynamics::mult(const Vec& u, const Vec& v, double t, Vec& a) {
  f_int_.swap(f_int_prev_);
  f_damp_.swap(f_damp_prev_);
  elastic_.internal_force(u, f_int_);
  const Vec& m = elastic_.lumped_mass();
  const int n = static_cast<int>(m.size());
  a.resize(n);
  const double* fi = f_int_.data();
  const double* md = m.data();
  double* ad = a.data();
  if (damping_.kind == Damping::Kind::kNone) {
    for (int d = 0; d < n; ++d) ad[d] = (fi[d] + 0.0) / md[d];
  } else {
    if (damping_.kind == Damping::Kind::kViscous) {
      f_damp_ = -damping_.coefficient * m.cwiseProduct(v);
    } else {
      for (int d = 0; d < n; ++d)
        f_damp_[d] = v[d] == 0.0 ? 0.0 : -damping_.coefficient * std::abs(f_int_[d]) * (v[d] > 0 ? 1.0 : -1.0);
    }
    for (int d : constrained_list_) f_damp_[d] = 0.0;
    const double* fd = f_damp_.data();
    for (int d = 0; d < n; ++d) ad[d] = (fi[d] + fd[d]) / md[d];
  }
  for (int d : constrained_list_) ad[d] = 0.0;
}

void ElasticDynamics::impose(double t, Vec& v) const {
  for (int d : boundary_.fixed_dofs) v[d] = 0.0;
  for (const auto& drive : boundary_.drives)
    for (int d : drive.dofs) v[d] = drive.velocity(t);
}

void CentralDifference::init(SecondOrderOperator& op, const Vec& u, Vec& v, double t) {
  op_ = &op;
  op.impose(t, v);
  op.mult(u, v, t, a_);
}

void CentralDifference::step(Vec& u, Vec& v, double& t, double dt) {
  v += 0.5 * dt * a_;
  op_->impose(t + 0.5 * dt, v);
  u += dt * v;
  op_->mult(u, v, t + dt, a_);
  v += 0.5 * dt * a_;
  t += dt;
  op_->impose(t, v);
}

// u_next = u + dt v_{n+1/2} in one pass: the sums of step's copy-then-add, without the copy.
void CentralDifference::step_from(const Vec& u, Vec& u_next, Vec& v, double& t, double dt) {
  v += 0.5 * dt * a_;
  op_->impose(t + 0.5 * dt, v);
  u_next = u + dt * v;
  op_->mult(u_next, v, t + dt, a_);
  v += 0.5 * dt * a_;
  t += dt;
  op_->impose(t, v);
}

namespace {

// The probe's mass sum mm, the same at every sample: computed once by region_mass, in the
// same order as the momentum sum.
double region_mass(const RegionProbe& p, const Vec& m) {
  double mm = 0.0;
  for (int n : p.nodes) mm += m[2 * n + p.component];
  return mm;
}

double region_velocity(const RegionProbe& p, double mm, const Vec& m, const Vec& v) {
  double mv = 0.0;
  for (int n : p.nodes) mv += m[2 * n + p.component] * v[2 * n + p.component];
  return mm > 0 ? mv / mm : 0.0;
}

double reaction_force(const ReactionProbe& p, const Vec& f_int) {
  double r = 0.0;
  for (int n : p.nodes) r -= f_int[2 * n + p.component];
  return r;
}

// The kinetic energy of the mean velocity (b - a) / dt over a step, on every dof or on the
// driven ones only.
double half_kinetic(const Vec& m, const std::vector<int>& driven, const Vec& a, const Vec& b, double dt,
                    bool driven_only) {
  double T = 0.0;
  if (driven_only)
    for (int d : driven) T += 0.5 * m[d] * (b[d] - a[d]) * (b[d] - a[d]) / (dt * dt);
  else
    T = 0.5 * m.dot((b - a).cwiseAbs2()) / (dt * dt);
  return T;
}

// Start of the leapfrog ledger: v_{-1/2} = v_0 - dt/2 a_0 on free dofs, u_{-1} = u_0 - dt v_{-1/2};
// the energies at step 0 (the drive's work: the velocity it imposes at t = 0).
EnergySample ledger_start(const ElasticDynamics& op, const Vec& u, const Vec& v, double dt, Vec& u_prev) {
  const ElasticOperator& elastic = op.elastic();
  const Vec& m = elastic.lumped_mass();
  const int N = static_cast<int>(u.size());
  Vec tmp(N);
  for (int d = 0; d < N; ++d)
    u_prev[d] = u[d] - dt * (v[d] - (op.constrained(d) ? 0.0 : 0.5 * dt * (op.internal_force()[d] + op.damping_force()[d]) / m[d]));
  elastic.internal_force(u_prev, tmp);
  EnergySample e;
  e.kinetic_J = 0.5 * m.dot(v.cwiseAbs2());
  e.strain_J = -0.5 * u.dot(op.internal_force());
  e.shadow_J = half_kinetic(m, op.driven_dofs(), u_prev, u, dt, false) - 0.5 * u.dot(tmp);
  e.boundary_work_J = half_kinetic(m, op.driven_dofs(), u_prev, u, dt, true);
  return e;
}

[[noreturn]] void unstable(long n, double t, double E, double supplied, double dt, double stable_dt) {
  std::ostringstream msg;
  msg << "continuum explicit run at step " << n << " (t = " << t << " s): "
      << (std::isfinite(E) ? "energy blow-up (" + std::to_string(E) + " J/m against " + std::to_string(supplied) + " J/m supplied)"
                           : std::string("non-finite state"))
      << "; likely cause: time step " << dt << " s above the stable step; element bound gives " << stable_dt
      << " s (2/omega_max)";
  throw UnstableError(msg.str());
}

}  // namespace

History simulate(ElasticDynamics& op, TimeStepper& stepper, Vec& u, Vec& v, const RunOptions& opt,
                 const std::vector<RegionProbe>& regions, const std::vector<ReactionProbe>& reactions) {
  if (!(opt.dt_s > 0) || opt.steps < 0 || opt.sample_every < 1) throw InputError("simulate: need dt > 0, steps >= 0, sample_every >= 1");
  const ElasticOperator& elastic = op.elastic();
  const Vec& m = elastic.lumped_mass();
  const std::vector<int>& driven = op.driven_dofs();
  const double dt = opt.dt_s;
  const int N = static_cast<int>(u.size());
  History h;
  h.sample_dt_s = dt * opt.sample_every;
  h.region.resize(regions.size());
  h.reaction.resize(reactions.size());

  double t = 0.0;
  stepper.init(op, u, v, t);
  Vec u_prev(N), u_next(N);
  EnergySample e = ledger_start(op, u, v, dt, u_prev);
  h.reference_energy_J = e.shadow_J - e.boundary_work_J;
  const double E_ref = h.reference_energy_J;
  double scale = 0.0;

  std::vector<double> region_m(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) region_m[r] = region_mass(regions[r], m);
  auto sample = [&]() {
    h.t_s.push_back(t);
    for (std::size_t r = 0; r < regions.size(); ++r) h.region[r].push_back(region_velocity(regions[r], region_m[r], m, v));
    for (std::size_t r = 0; r < reactions.size(); ++r) h.reaction[r].push_back(reaction_force(reactions[r], op.internal_force()));
    h.energy.push_back(e);
  };
  sample();
  if (opt.frame) opt.frame(0, t, u, v);

  // Without damping f_damp is zero throughout, and so (while the state is finite, which the
  // blow-up check below ensures) its dot product: D stays +0 without forming it.
  const bool damped = op.damping().kind != Damping::Kind::kNone;
  for (long n = 1; n <= opt.steps; ++n) {
    stepper.step_from(u, u_next, v, t, dt);  // ledger level k = n - 1: u_prev = u_{k-1}, u = u_k, u_next = u_{k+1}
    // The forces at u_k: those of the operator's call before the step's one.
    const Vec& f_int = op.previous_internal_force();
    const Vec& f_damp = op.previous_damping_force();

    for (int d : driven) {
      const double R = m[d] * (u_next[d] - 2 * u[d] + u_prev[d]) / (dt * dt) - f_int[d];
      e.boundary_work_J += 0.5 * R * (u_next[d] - u_prev[d]);
    }
    if (damped) e.damping_J -= 0.5 * f_damp.dot(u_next - u_prev);
    e.shadow_J = half_kinetic(m, driven, u, u_next, dt, false) - 0.5 * u_next.dot(f_int);
    u_prev.swap(u);
    u.swap(u_next);
    e.kinetic_J = 0.5 * m.dot(v.cwiseAbs2());
    e.strain_J = -0.5 * u.dot(op.internal_force());
    e.t_s = t;

    const double E = e.kinetic_J + e.strain_J;
    const double supplied = std::abs(E_ref) + std::abs(e.boundary_work_J) + std::abs(e.damping_J);
    if (!std::isfinite(E) || E > opt.blowup_factor * supplied) unstable(n, t, E, supplied, dt, elastic.stable_step());
    scale = std::max(scale, supplied);
    if (scale > 0)
      h.max_ledger_error = std::max(h.max_ledger_error, std::abs(e.shadow_J - E_ref - e.boundary_work_J + e.damping_J) / scale);
    if (n % opt.sample_every == 0) sample();
    if (opt.frame && ((opt.frame_every && n % opt.frame_every == 0) || n == opt.steps)) opt.frame(n, t, u, v);
    if (interrupt::pending())  // SIGINT or SIGTERM: stop between steps (core/interrupt.h)
      interrupt::raise_pending(("continuum step " + std::to_string(n) + " of " + std::to_string(opt.steps)).c_str());
  }
  h.steps = opt.steps;
  return h;
}

}  // namespace granlab::continuum
