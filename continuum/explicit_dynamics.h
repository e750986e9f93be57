// Explicit elastodynamics:  M u'' = f_int(u) + f_damp(u') + reactions on constrained dofs,
// written as a time-dependent operator (a = M^-1 f on free dofs; essential velocities imposed
// on constrained ones) driven by an interchangeable time stepper, MFEM style.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "continuum/elastic_operator.h"

namespace granlab::continuum {

// A prescribed velocity on a set of dofs: v(t) = value for t < t_end_s, 0 from then on (the
// dofs stay where they stopped). t_end_s = infinity is a constant rate.
struct VelocityDrive {
  std::vector<int> dofs;
  double value_m_s = 0.0;
  double t_end_s = std::numeric_limits<double>::infinity();
  double velocity(double t) const { return t < t_end_s ? value_m_s : 0.0; }
};

// Damping for quasi-static loading (off in wave tests):
//   viscous: f_d = -c M v            (c in 1/s, mass proportional)
//   local:   f_d,i = -alpha |f_i| sign(v_i)   (Cundall's local non-viscous damping, 0 <= alpha < 1,
//            f the unbalanced internal force on the dof)
struct Damping {
  enum class Kind { kNone, kViscous, kLocal } kind = Kind::kNone;
  double coefficient = 0.0;
};

struct Boundary {
  std::vector<VelocityDrive> drives;
  std::vector<int> fixed_dofs;  // v = 0 throughout
};

// The operator interface a stepper drives: u'' = a(u, u', t) with essential velocities.
class SecondOrderOperator {
 public:
  virtual ~SecondOrderOperator() = default;
  virtual int size() const = 0;
  virtual void mult(const Vec& u, const Vec& v, double t, Vec& a) = 0;  // 0 on constrained dofs
  virtual void impose(double t, Vec& v) const = 0;
};

class ElasticDynamics : public SecondOrderOperator {
 public:
  ElasticDynamics(const ElasticOperator& elastic, Boundary boundary, Damping damping);
  int size() const override { return elastic_.num_dofs(); }
  // a = M^-1 (f_int(u) + f_damp(v)) on free dofs. Keeps both forces for the ledger and probes,
  // and those of the call before (the previous_* buffers: swapped, not copied).
  void mult(const Vec& u, const Vec& v, double t, Vec& a) override;
  void impose(double t, Vec& v) const override;

  const ElasticOperator& elastic() const { return elastic_; }
  const Boundary& boundary() const { return boundary_; }
  const Damping& damping() const { return damping_; }
  const Vec& internal_force() const { return f_int_; }
  const Vec& damping_force() const { return f_damp_; }
  const Vec& previous_internal_force() const { return f_int_prev_; }
  const Vec& previous_damping_force() const { return f_damp_prev_; }
  const std::vector<int>& driven_dofs() const { return driven_; }
  bool constrained(int dof) const { return constrained_[dof] != 0; }

 private:
  const ElasticOperator& elastic_;
  Boundary boundary_;
  Damping damping_;
  std::vector<char> constrained_;
  std::vector<int> constrained_list_;  // the dofs with constrained_ set, ascending
  std::vector<int> driven_;
  Vec f_int_, f_damp_, f_int_prev_, f_damp_prev_;
};

class TimeStepper {
 public:
  virtual ~TimeStepper() = default;
  virtual void init(SecondOrderOperator& op, const Vec& u, Vec& v, double t) = 0;
  virtual void step(Vec& u, Vec& v, double& t, double dt) = 0;
  // The same step from u into u_next (u unchanged), without a copy where the stepper can.
  virtual void step_from(const Vec& u, Vec& u_next, Vec& v, double& t, double dt) {
    u_next = u;
    step(u_next, v, t, dt);
  }
};

// Central differences in velocity-Verlet form (identical trajectories, velocities at full steps):
//   v_{n+1/2} = v_n + dt/2 a_n          (constrained dofs: v(t_{n+1/2}))
//   u_{n+1}   = u_n + dt v_{n+1/2}
//   a_{n+1}   = M^-1 f(u_{n+1}, v_{n+1/2})   (damping lagged half a step: still explicit)
//   v_{n+1}   = v_{n+1/2} + dt/2 a_{n+1}  (constrained dofs: v(t_{n+1}))
// Stable for dt < 2 / omega_max (undamped).
class CentralDifference : public TimeStepper {
 public:
  void init(SecondOrderOperator& op, const Vec& u, Vec& v, double t) override;
  void step(Vec& u, Vec& v, double& t, double dt) override;
  void step_from(const Vec& u, Vec& u_next, Vec& v, double& t, double dt) override;

 private:
  SecondOrderOperator* op_ = nullptr;
  Vec a_;
};

// Mass-weighted mean velocity component of a node set (a DEM "region").
struct RegionProbe {
  std::string name;
  std::vector<int> nodes;
  int component = 1;  // 0: v_x, 1: v_y
  double height_m = 0.0;
};
// Force the supports apply to a node set, quasi-statically: R = -sum f_int (boundary inertia
// left out).
struct ReactionProbe {
  std::string name;
  std::vector<int> nodes;
  int component = 1;
};

// Energy per unit thickness (J/m). Central differences conserve, for a linear system and
// exactly up to round-off, the discrete (shadow) energy at half steps
//   H_{n+1/2} = 1/2 v_{n+1/2}^T M v_{n+1/2} + 1/2 u_n^T K u_{n+1},   v_{n+1/2} = (u_{n+1} - u_n)/dt,
// which follows from M (v_{n+1/2} - v_{n-1/2}) = dt (f_n + R_n) dotted with (u_{n+1} - u_{n-1})/(2 dt).
// The ledger: H_{n+1/2} - H_ref = W_n - D_n, with the boundary work and the damping dissipation
//   W += R_n . (u_{n+1} - u_{n-1}) / 2,  R_n = M (u_{n+1} - 2 u_n + u_{n-1}) / dt^2 - f_int,n
//        (the reaction on the driven dofs, including what accelerates the driven nodes),
//   D -= f_d,n . (u_{n+1} - u_{n-1}) / 2.
// The plain energy T_n + U_n at full steps differs from H by a bounded O(dt^2) oscillation
// (docs/physics.md section 5) and is what the blow-up check uses (H stays bounded even when unstable).
struct EnergySample {
  double t_s = 0.0;
  double kinetic_J = 0.0, strain_J = 0.0;  // T_n, U_n at the sample time
  double shadow_J = 0.0;                    // H_{n-1/2}
  double boundary_work_J = 0.0, damping_J = 0.0;
};

struct History {
  double sample_dt_s = 0.0;
  std::vector<double> t_s;
  std::vector<std::vector<double>> region;    // [probe][sample]
  std::vector<std::vector<double>> reaction;  // [probe][sample]
  std::vector<EnergySample> energy;           // one per sample
  double reference_energy_J = 0.0;  // H_ref: H_{-1/2} without the driven nodes' imposed kinetic energy
  double max_ledger_error = 0.0;     // max |H - H_ref - W + D| / max(|H_ref| + |W| + |D|), all steps
  long steps = 0;
};

struct RunOptions {
  double dt_s = 0.0;
  long steps = 0;
  int sample_every = 1;
  // Unstable when the mechanical energy exceeds this factor times everything put in.
  double blowup_factor = 100.0;
  // Frames for ParaView (continuum/frames.h): at step 0, every frame_every steps and at the
  // last step; empty: none.
  long frame_every = 0;
  std::function<void(long step, double t_s, const Vec& u, const Vec& v)> frame;
};

// Runs the stepper, sampling probes and the ledger every sample_every steps (and at step 0).
// Throws UnstableError (step, cause, stable step) on a non-finite state or an energy blow-up.
History simulate(ElasticDynamics& op, TimeStepper& stepper, Vec& u, Vec& v, const RunOptions& options,
                 const std::vector<RegionProbe>& regions, const std::vector<ReactionProbe>& reactions = {});

}  // namespace granlab::continuum
