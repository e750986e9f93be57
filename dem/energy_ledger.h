// The energy ledger of a run, sampled with the probes (docs/physics.md section 5). With
// E = kinetic + bond + contact + gravity (potential, -m g . x) and its shadow
//     H = E - dt^2/8 sum(|F|^2/m + T^2/I)      over the free particles,
// the balance is H(t) - H(0) = drive_work - damping - contact_loss - released, where
// released is the strain energy lost to crack growth and breaks. The plain E obeys it up
// to Verlet's bounded O(dt^2) swing. This file measures each term; the step loop
// of dem/simulation.h calls it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact.h"
#include "dem/stable_step.h"
#include "dem/state.h"

namespace granlab::dem {

struct Ledger {
  std::vector<double> kinetic, bond, contact, gravity, drive_work, damping, contact_loss,
      released, shadow;
  double balance_error(std::size_t k) const;  // (E_k - E_0) - (inputs - losses)
};

// Total kinetic energy of the free particles (translation and rotation).
double kinetic_energy(const Particles& p);

// The terms a run accumulates between samples; contact energy and loss live in ContactState.
struct EnergyTerms {
  double bond = 0;        // U of the intact bonds, as of the last sample or change
  double gravity = 0;     // -sum m g . x over the free particles, at the last evaluation
  double drive_work = 0;  // work done by the drives so far
  double damping = 0;     // energy removed by local damping so far
  double released = 0;    // strain energy released by crack growth and breaks so far
};

// -dt^2/8 sum(|F|^2/m + T^2/I) over the free particles: H = E + this.
double shadow_correction(const Particles& p, const std::vector<std::int32_t>& free, double dt_s);

// Appends one sample of every term to the ledger (the kinetic energy is measured now).
void record_energy(Ledger& ledger, const Particles& p, const std::vector<std::int32_t>& free, double dt_s,
                   const EnergyTerms& e, const ContactState& contacts);

// Work of local damping over half a step, trapezoid in the force: with F_d the damping
// force of the last evaluation and v the current velocity, damping += -dt/2 F_d . v per
// free particle (translation and rotation).
void add_damping_work(double& damping, const Particles& p, const std::vector<std::int32_t>& free,
                      const std::vector<double>& damp_fx, const std::vector<double>& damp_fy,
                      const std::vector<double>& damp_t, double dt_s);

// Work of the drives over one step: the driver applies -F_internal to its particles, so with
// the trapezoid over the drift, drive_work -= dt/2 ((F_n + F_n+1) . v); then F_n := F_n+1.
void add_drive_work(double& drive_work, const Particles& p, const std::vector<std::int32_t>& kinematic,
                    const std::vector<double>& kin_vx, const std::vector<double>& kin_vy,
                    std::vector<double>& kin_fx, std::vector<double>& kin_fy, double dt_s);

// The run's energy scale at the start: |kinetic| + |bond| + contact + |gravity| of sample 0.
double initial_energy_scale(const Ledger& ledger, const EnergyTerms& e, const ContactState& contacts);

// Throws UnstableError when E = kinetic + bond + contact is not finite or exceeds 1e3 times
// the scale of the energies the run has seen (initial scale, inputs and losses), naming the
// step and its fraction of the stable step as the likely cause.
void check_energy_bounded(double kinetic, const EnergyTerms& e, const ContactState& contacts, double scale0,
                          std::size_t step, double dt_s, const StableStep& stable);

}  // namespace granlab::dem
