// Contacts (docs/physics.md section 5): the linear spring-dashpot's collision against its
// analytic solution, and the Verlet skin's promise that a bonded sample at rest pays for no
// search.
//
// Head-on collision of two equal disks with normal stiffness k, reduced mass m/2 and
// damping ratio zeta: a damped half oscillation of frequency omega_d = omega_0
// sqrt(1 - zeta^2), omega_0 = sqrt(2 k / m), so the contact lasts pi / omega_d and the
// restitution coefficient is e = exp(-zeta pi / sqrt(1 - zeta^2)). (The force is not
// allowed to pull, which ends the contact slightly early: a shift of order zeta^2.)
#include <gtest/gtest.h>

#include <cmath>

#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

struct Collision {
  double restitution = 0, duration_s = 0;
};

constexpr double kR = 1e-3, kV = 0.1;

// Two disks of radius kR, 10 um apart, meeting at kV each, the second `offset` radii off the
// line of centres.
World two_disks(double zeta, double offset, double friction, double skin_radii) {
  World w;
  w.p.add(0.0, 0.0, kR, 2650);
  w.p.add(2 * kR + 1e-5, offset * kR, kR, 2650);
  w.p.vx[0] = kV;
  w.p.vx[1] = -kV;
  w.contacts = true;
  w.contact.kn_N_m = 1e6;
  w.contact.kt_N_m = 5e5;
  w.contact.damping_ratio = zeta;
  w.contact.friction = friction;
  w.contact.skin_m = skin_radii * kR;
  return w;
}

Collision collide(double zeta) {
  World w = two_disks(zeta, 0.0, 0.5, 0.1);
  const double R = kR, v = kV;
  const double omega0 = std::sqrt(2.0 * w.contact.kn_N_m / w.p.m[0]);
  StableStep st;
  st.dt_stable_s = 2.0 / omega0;
  RunOptions o;
  o.dt_s = 1e-3 * M_PI / omega0;  // a thousand steps per contact
  o.steps = 1;
  Collision c;
  double t = 0, t_in = -1, t_out = -1;
  for (int k = 0; k < 4000 && t_out < 0; ++k) {
    run(w, o, st);
    t += o.dt_s;
    const double gap = w.p.x[1] - w.p.x[0] - 2 * R;
    if (gap < 0 && t_in < 0) t_in = t;
    if (t_in >= 0 && w.p.fx[1] == 0.0 && gap > -1e-9) t_out = t;
  }
  c.duration_s = t_out - t_in;
  c.restitution = (w.p.vx[1] - w.p.vx[0]) / (2 * v);
  return c;
}

}  // namespace

TEST(Contact, ElasticCollisionBouncesBackInHalfAPeriod) {
  const Collision c = collide(0.0);
  const double omega0 = std::sqrt(2.0 * 1e6 / (2650 * M_PI * 1e-6));
  EXPECT_NEAR(c.restitution, 1.0, 1e-3);                 // Verlet's error over the contact
  EXPECT_NEAR(c.duration_s * omega0 / M_PI, 1.0, 5e-3);  // within the step resolution
}

TEST(Contact, DampedCollisionFollowsTheRestitutionLaw) {
  for (double zeta : {0.05, 0.1, 0.2}) {
    const Collision c = collide(zeta);
    const double e = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
    // The no-pull clamp shifts e by O(zeta^2): 3 zeta^2 bounds it for these ratios.
    EXPECT_NEAR(c.restitution, e, 3 * zeta * zeta) << zeta;
    EXPECT_GT(c.restitution, e - 1e-3) << zeta;  // the clamp can only release energy later, never add loss
  }
}

// The ledger through coarse collisions (docs/physics.md section 5.5): the spring switches on
// and off between steps, and an oblique pair with friction slides.
struct CoarseCollision {
  double ke0 = 0, loss = 0, onset = 0, contact = 0, balance = 0;
};
CoarseCollision coarse_collision(double zeta, double offset, double steps_per_contact) {
  World w = two_disks(zeta, offset, 0.2, 0.5);
  const double omega0 = std::sqrt(2.0 * w.contact.kn_N_m / w.p.m[0]);
  StableStep st;
  st.dt_stable_s = 2.0 / omega0;
  RunOptions o;
  o.dt_s = M_PI / omega0 / steps_per_contact;
  o.steps = std::size_t(10 * steps_per_contact);
  const RunResult r = run(w, o, st);
  const Ledger& g = r.ledger;
  const std::size_t last = g.shadow.size() - 1;
  return {g.kinetic[0], g.contact_loss[last], g.contact_onset[last], g.contact[last], g.balance_error(last)};
}

// Head on, six steps per contact: with the onset and separation terms the balance is exact to
// round-off (measured 1e-14 of the kinetic energy), where without them it misses by the onset
// term (measured 0.2 % undamped, 6 % damped).
TEST(Contact, LedgerClosesThroughACoarseHeadOnCollision) {
  for (double zeta : {0.0, 0.3}) {
    const CoarseCollision c = coarse_collision(zeta, 0.0, 6);
    EXPECT_EQ(c.contact, 0.0) << zeta;  // apart again
    EXPECT_GT(std::abs(c.onset), 1e-3 * c.ke0) << zeta;
    EXPECT_LT(std::abs(c.balance), 1e-12 * c.ke0) << zeta;
  }
}

// Oblique, with friction sliding: what remains is the contact normal's turn within a step,
// which falls with the step (measured 9e-4 and 5e-6 of the kinetic energy at 12 steps per
// contact, undamped and damped; 0.13 and 0.39 of that at 24).
TEST(Contact, LedgerOfASlidingCollisionConvergesWithTheStep) {
  for (double zeta : {0.0, 0.3}) {
    const CoarseCollision coarse = coarse_collision(zeta, 0.3, 12), fine = coarse_collision(zeta, 0.3, 24);
    EXPECT_GT(fine.loss, 1e-3 * fine.ke0) << zeta;  // friction did work
    EXPECT_LT(std::abs(coarse.balance), 2e-3 * coarse.ke0) << zeta;
    EXPECT_LT(std::abs(fine.balance), 0.5 * std::abs(coarse.balance)) << zeta;
  }
}

TEST(Contact, BondedSampleAtRestBuildsTheCandidateListOnce) {
  World w = square_lattice(10, 10);
  randomise_velocities(w, 1e-4, 0.1, 3);  // ringing far below half the skin
  w.contacts = true;
  w.contact.kn_N_m = 1e6;
  w.contact.kt_N_m = 5e5;
  w.contact.skin_m = 0.2e-3;
  const StableStep st = stable_step(w.p, w.bonds, &w.contact);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = 5000;
  o.sample_every = 1000;
  const RunResult r = run(w, o, st);
  EXPECT_TRUE(r.plan.contacts);
  EXPECT_EQ(r.contact_builds, 1u);
}

TEST(Contact, PlanRunsNoSearchWhenContactsAreOff) {
  World w = square_lattice(6, 6);
  RunOptions o;
  o.dt_s = 1e-8;
  o.steps = 100;
  StableStep st;
  st.dt_stable_s = 1;
  const RunResult r = run(w, o, st);
  EXPECT_FALSE(r.plan.contacts);
  EXPECT_EQ(r.contact_builds, 0u);
}
