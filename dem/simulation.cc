#include "dem/simulation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "dem/bond_kernel.h"
#include "core/errors.h"

#include "core/threads.h"

namespace granlab::dem {

std::string RunPlan::describe() const {
  std::ostringstream s;
  auto line = [&](const char* name, bool on, const char* why) {
    s << "  " << (on ? "[run ] " : "[skip] ") << name << ": " << why << "\n";
  };
  s << "run plan (decided once from the scene):\n";
  line("bond forces", bonds, bonds ? "the sample has bonds" : "no bonds");
  line("contact search and forces", contacts, contacts ? "contacts enabled" : "contacts not enabled: no search runs");
  line("gravity", gravity, gravity ? "gravity set" : "gravity not set");
  line("local damping", damping, damping ? "damping set" : "damping not set");
  line("kinematic boundaries", kinematics, kinematics ? "driven or fixed groups" : "no driven groups");
  line("crack growth and breakage", evolution, evolution ? "crack growth on" : "crack growth off");
  line("region velocity probe", region_probe, region_probe ? "regions requested" : "no regions");
  line("reaction probe", reaction_probe, reaction_probe ? "reaction group requested" : "no reaction group");
  line("energy ledger", true, "always (sampled with the probes)");
  s << "  memory order: " << memory_order << "\n";
  return s.str();
}

RunPlan plan_run(const World& w, const RunOptions& o) {
  RunPlan plan;
  plan.bonds = w.bonds.count_intact() > 0;
  plan.contacts = w.contacts;
  plan.gravity = w.gravity && (w.gx_m_s2 != 0 || w.gy_m_s2 != 0);
  plan.damping = w.local_damping > 0;
  plan.kinematics = !w.drives.empty();
  plan.evolution = bool(o.evolution.update);
  plan.region_probe = !o.region_probe.regions.empty();
  plan.reaction_probe = o.reaction_group >= 0;
  plan.memory_order = w.memory_order;
  return plan;
}

double Ledger::balance_error(std::size_t k) const {
  // The shadow energy closes the balance exactly for a linear network: over one Verlet
  // step, T + U changes by the trapezoid work of the non-conservative forces plus
  // dt^2/8 sum(|F_{n+1}|^2 - |F_n|^2)/m, which the shadow term cancels.
  return (shadow[k] - shadow[0]) - (drive_work[k] - damping[k] - contact_loss[k] - released[k]);
}

double kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.inv_m[k] > 0) e += 0.5 * (p.m[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) + p.I[k] * p.w[k] * p.w[k]);
  return e;
}

namespace {

// Mutable state of the step loop shared by the force stages.
struct Loop {
  World& w;
  const RunOptions& o;
  ContactState contacts;
  double u_bond = 0;
  BondSchedule schedule;
  double gravity_pe = 0;
  std::vector<std::int32_t> free, kinematic;  // particle lists
  std::vector<double> kin_vx, kin_vy;         // velocity of each kinematic particle now
  std::vector<double> kin_fx, kin_fy;         // internal force on kinematic particles, previous step
  std::vector<int> kin_drive;
  std::vector<double> damp_fx, damp_fy, damp_t;  // damping force of the last evaluation
  double drive_work = 0, damping_loss = 0, released = 0;
  std::size_t broken = 0;
  bool forces_cleared = false;  // the fused kick-drift already zeroed the force arrays
};

using Stage = void (*)(Loop&);

void stage_clear(Loop& L) {
  if (L.forces_cleared) {
    L.forces_cleared = false;
    return;
  }
  Particles& p = L.w.p;
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.t.begin(), p.t.end(), 0.0);
}
void stage_bonds(Loop& L) { add_bond_forces(L.w.p, L.w.bonds, L.schedule); }
void stage_contacts(Loop& L) { add_contact_forces(L.w.p, L.contacts, L.w.contact, L.o.dt_s); }
void stage_gravity(Loop& L) {
  Particles& p = L.w.p;
  double pe = 0.0;
  for (int k : L.free) {
    p.fx[k] += p.m[k] * L.w.gx_m_s2;
    p.fy[k] += p.m[k] * L.w.gy_m_s2;
    pe -= p.m[k] * (L.w.gx_m_s2 * p.x[k] + L.w.gy_m_s2 * p.y[k]);
  }
  L.gravity_pe = pe;
}
// Cundall's local damping: F_d = -alpha |F| sign(v) per component, v the half-step
// velocity. It always opposes motion, so it only removes energy.
void stage_damping(Loop& L) {
  Particles& p = L.w.p;
  const double a = L.w.local_damping;
  for (int k : L.free) {
    const double dfx = -a * std::abs(p.fx[k]) * (p.vx[k] > 0 ? 1.0 : (p.vx[k] < 0 ? -1.0 : 0.0));
    const double dfy = -a * std::abs(p.fy[k]) * (p.vy[k] > 0 ? 1.0 : (p.vy[k] < 0 ? -1.0 : 0.0));
    const double dt = -a * std::abs(p.t[k]) * (p.w[k] > 0 ? 1.0 : (p.w[k] < 0 ? -1.0 : 0.0));
    p.fx[k] += dfx;
    p.fy[k] += dfy;
    p.t[k] += dt;
    L.damp_fx[k] = dfx;
    L.damp_fy[k] = dfy;
    L.damp_t[k] = dt;
  }
}

double shadow_correction(const Loop& L) {
  // H_shadow = T + U - dt^2/8 sum(|F|^2/m + T^2/I) (physics.md section 5).
  const Particles& p = L.w.p;
  double s = 0.0;
  for (int k : L.free) s += (p.fx[k] * p.fx[k] + p.fy[k] * p.fy[k]) * p.inv_m[k] + p.t[k] * p.t[k] * p.inv_I[k];
  return -L.o.dt_s * L.o.dt_s / 8.0 * s;
}

}  // namespace

RunResult run(World& w, const RunOptions& o, const StableStep& stable) {
  const auto t_start = std::chrono::steady_clock::now();
  RunResult res;
  res.plan = plan_run(w, o);
  res.dt_s = o.dt_s;
  Particles& p = w.p;
  const std::size_t n = p.size();
  const double dt = o.dt_s;

  Loop L{w, o, {}, 0, {}, 0, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, 0, 0, 0, 0};
  apply_kinematics(w);
  std::vector<int> drive_of(n, -1);
  for (std::size_t d = 0; d < w.drives.size(); ++d)
    for (int k : w.groups.at(w.drives[d].group).members) drive_of[k] = int(d);
  for (std::size_t k = 0; k < n; ++k) {
    if (drive_of[k] >= 0) {
      L.kinematic.push_back(int(k));
      L.kin_drive.push_back(drive_of[k]);
    } else {
      L.free.push_back(int(k));
    }
  }
  L.kin_vx.assign(L.kinematic.size(), 0.0);
  L.kin_vy.assign(L.kinematic.size(), 0.0);
  L.kin_fx.assign(L.kinematic.size(), 0.0);
  L.kin_fy.assign(L.kinematic.size(), 0.0);
  L.damp_fx.assign(n, 0.0);
  L.damp_fy.assign(n, 0.0);
  L.damp_t.assign(n, 0.0);
  if (res.plan.contacts) set_bonded_pairs(L.contacts, w.bonds);
  if (res.plan.bonds) L.schedule = colour_bonds(w.bonds, n);

  // The plan: the force stages of this run, in order. Nothing else runs per step.
  std::vector<Stage> stages{stage_clear};
  if (res.plan.bonds) stages.push_back(stage_bonds);
  if (res.plan.contacts) stages.push_back(stage_contacts);
  if (res.plan.gravity) stages.push_back(stage_gravity);
  if (res.plan.damping) stages.push_back(stage_damping);
  auto forces = [&] {
    for (Stage s : stages) s(L);
  };

  auto set_kinematic_velocity = [&](double t) {
    for (std::size_t a = 0; a < L.kinematic.size(); ++a) {
      const Drive& d = w.drives[L.kin_drive[a]];
      const bool on = t < d.until_s;
      const int k = L.kinematic[a];
      p.vx[k] = L.kin_vx[a] = on ? d.vx_m_s : 0.0;
      p.vy[k] = L.kin_vy[a] = on ? d.vy_m_s : 0.0;
      p.w[k] = 0.0;
    }
  };

  const std::size_t nreg = o.region_probe.regions.size();
  res.region_velocity.assign(nreg, {});
  const std::size_t nsamples = o.steps / std::max<std::size_t>(1, o.sample_every) + 2;
  res.time_s.reserve(nsamples);
  for (auto& r : res.region_velocity) r.reserve(nsamples);
  auto sample = [&](double t) {
    if (res.plan.bonds) L.u_bond = bond_energy(p, w.bonds);
    res.time_s.push_back(t);
    for (std::size_t r = 0; r < nreg; ++r) {
      const auto& members = o.region_probe.regions[r];
      const auto& v = o.region_probe.component == 0 ? p.vx : p.vy;
      double s = 0.0;
      for (int k : members) s += v[k];
      res.region_velocity[r].push_back(members.empty() ? 0.0 : s / double(members.size()));
    }
    if (res.plan.reaction_probe) {
      double rx = 0, ry = 0;
      for (int k : w.groups[o.reaction_group].members) {
        rx -= p.fx[k];
        ry -= p.fy[k];
      }
      res.reaction_x_N_m.push_back(rx);
      res.reaction_y_N_m.push_back(ry);
    }
    Ledger& g = res.ledger;
    g.kinetic.push_back(kinetic_energy(p));
    g.bond.push_back(L.u_bond);
    g.contact.push_back(L.contacts.energy);
    g.gravity.push_back(L.gravity_pe);
    g.drive_work.push_back(L.drive_work);
    g.damping.push_back(L.damping_loss);
    g.contact_loss.push_back(L.contacts.dissipated);
    g.released.push_back(L.released);
    g.shadow.push_back(g.kinetic.back() + L.u_bond + L.contacts.energy + L.gravity_pe + shadow_correction(L));
  };

  set_kinematic_velocity(0.0);
  forces();
  for (std::size_t a = 0; a < L.kinematic.size(); ++a) {
    L.kin_fx[a] = p.fx[L.kinematic[a]];
    L.kin_fy[a] = p.fy[L.kinematic[a]];
  }
  sample(0.0);
  const double e_scale0 =
      std::abs(res.ledger.kinetic[0]) + std::abs(L.u_bond) + L.contacts.energy + std::abs(L.gravity_pe);
  const std::size_t progress_every = o.progress ? std::max<std::size_t>(1, o.steps / 10) : 0;
  const auto t_loop = std::chrono::steady_clock::now();

  // Per-particle loops go parallel only where threads pay (each is trivially deterministic).
  const bool big = n > 50000;
  const std::ptrdiff_t n_free = std::ptrdiff_t(L.free.size());
  auto kick_range = [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    const int* fr = L.free.data();
    for (std::ptrdiff_t a = lo; a < hi; ++a) {
      const int k = fr[a];
      p.vx[k] += 0.5 * dt * p.fx[k] * p.inv_m[k];
      p.vy[k] += 0.5 * dt * p.fy[k] * p.inv_m[k];
      p.w[k] += 0.5 * dt * p.t[k] * p.inv_I[k];
    }
  };
  // range(lo, hi) over [0, count): one call, or one contiguous chunk per thread.
  auto over = [&](std::ptrdiff_t count, auto&& range) {
    if (!big) return range(std::ptrdiff_t(0), count);
#pragma omp parallel
    {
      const std::ptrdiff_t nt = threads::team_size(), id = threads::thread_id(), chunk = (count + nt - 1) / nt;
      range(std::min(count, id * chunk), std::min(count, (id + 1) * chunk));
    }
  };
  auto kick = [&] { over(n_free, kick_range); };
  auto drift_range = [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      p.x[k] += dt * p.vx[k];
      p.y[k] += dt * p.vy[k];
      p.phi[k] += dt * p.w[k];
    }
  };
  auto drift = [&] { over(std::ptrdiff_t(n), drift_range); };
  // Without kinematic boundaries every particle is free, and the first kick, the drift and
  // the clearing of the forces are one pass over the particles (F_n is not needed after
  // the kick: the ledger sampled it already).
  const bool fused = !res.plan.kinematics && L.free.size() == n;
  auto kick_drift_clear_range = [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    double* __restrict x = p.x.data();
    double* __restrict y = p.y.data();
    double* __restrict phi = p.phi.data();
    double* __restrict vx = p.vx.data();
    double* __restrict vy = p.vy.data();
    double* __restrict w = p.w.data();
    double* __restrict fx = p.fx.data();
    double* __restrict fy = p.fy.data();
    double* __restrict tq = p.t.data();
    const double* __restrict im = p.inv_m.data();
    const double* __restrict iI = p.inv_I.data();
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      vx[k] += 0.5 * dt * fx[k] * im[k];
      vy[k] += 0.5 * dt * fy[k] * im[k];
      w[k] += 0.5 * dt * tq[k] * iI[k];
      fx[k] = fy[k] = tq[k] = 0.0;
      x[k] += dt * vx[k];
      y[k] += dt * vy[k];
      phi[k] += dt * w[k];
    }
  };
  auto kick_drift_clear = [&] {
    L.forces_cleared = true;
    over(std::ptrdiff_t(n), kick_drift_clear_range);
  };
  for (std::size_t step = 1; step <= o.steps; ++step) {
    const double t_half = (double(step) - 0.5) * dt;
    if (fused && !res.plan.damping) {
      kick_drift_clear();
    } else {
      // Kick (free), set (kinematic), drift (all).
      kick();
      if (res.plan.kinematics) set_kinematic_velocity(t_half);
      // Damping work over the step, trapezoid in the force: -(F_d,n + F_d,n+1)/2 . dx.
      if (res.plan.damping)
        for (int k : L.free)
          L.damping_loss -= 0.5 * dt * (L.damp_fx[k] * p.vx[k] + L.damp_fy[k] * p.vy[k] + L.damp_t[k] * p.w[k]);
      drift();
    }
    forces();
    if (res.plan.damping)
      for (int k : L.free)
        L.damping_loss -= 0.5 * dt * (L.damp_fx[k] * p.vx[k] + L.damp_fy[k] * p.vy[k] + L.damp_t[k] * p.w[k]);
    // Work of the drives: the driver applies -F_internal; trapezoid over the drift.
    for (std::size_t a = 0; a < L.kinematic.size(); ++a) {
      const int k = L.kinematic[a];
      L.drive_work -= 0.5 * dt * ((L.kin_fx[a] + p.fx[k]) * L.kin_vx[a] + (L.kin_fy[a] + p.fy[k]) * L.kin_vy[a]);
      L.kin_fx[a] = p.fx[k];
      L.kin_fy[a] = p.fy[k];
    }
    kick();
    if (res.plan.kinematics) set_kinematic_velocity(double(step) * dt);
    if (res.plan.evolution) {
      double released = 0.0;
      const std::size_t nb = o.evolution.update(w, double(step) * dt, released);
      L.released += released;
      if (released != 0.0 || nb) {
        // Stiffnesses changed: the stored energy must follow them.
        L.u_bond = bond_energy(p, w.bonds);
        if (res.plan.contacts) set_bonded_pairs(L.contacts, w.bonds);
      }
      L.broken += nb;
      if (nb && o.evolution.stop_on_break) {
        res.stopped_on_break = true;
        res.steps_done = step;
        sample(double(step) * dt);
        break;
      }
    }
    const bool sampled = step % o.sample_every == 0;
    if (sampled) sample(double(step) * dt);
    if (step % o.energy_check_every == 0 || sampled) {
      const double ke = kinetic_energy(p);
      if (res.plan.bonds && !sampled) L.u_bond = bond_energy(p, w.bonds);
      const double e = ke + L.u_bond + L.contacts.energy;
      const double scale = 1e3 * (e_scale0 + std::abs(L.drive_work) + std::abs(L.gravity_pe) + L.damping_loss +
                                  L.contacts.dissipated + L.released) + 1e-300;
      if (!std::isfinite(e) || e > scale) {
        std::ostringstream msg;
        msg << "at step " << step << " (t = " << double(step) * dt << " s) the "
            << (std::isfinite(e) ? "energy ran away (" + std::to_string(e) + " J/m against a scale of " +
                                       std::to_string(scale / 1e3) + ")"
                                 : std::string("state became non-finite"))
            << "; likely cause: the step dt = " << dt << " s is " << dt / stable.dt_stable_s
            << " of the stable step " << stable.dt_stable_s << " s (" << stable.method
            << "); use a fraction below 1";
        throw UnstableError(msg.str());
      }
    }
    if (progress_every && step % progress_every == 0)
      std::fprintf(stderr, "  step %zu / %zu (%.0f %%)\n", step, o.steps, 100.0 * double(step) / double(o.steps));
    res.steps_done = step;
  }
  res.bonds_broken = L.broken;
  res.contact_builds = L.contacts.builds;
  const auto t_end = std::chrono::steady_clock::now();
  res.wall_s = std::chrono::duration<double>(t_end - t_start).count();
  res.loop_wall_s = std::chrono::duration<double>(t_end - t_loop).count();
  return res;
}

}  // namespace granlab::dem
