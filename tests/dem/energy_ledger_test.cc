// The energy ledger through crack growth and breaks (docs/physics.md section 5.5): the balance
// H - H_0 = drive_work - damping - contact_loss - contact_onset - released - released_shadow closes on the
// shipped breaking scenes, damped and undamped, with contacts; the guard stops a run whose
// ledger misses a term; a step above the stable one never ends as a result.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/data_dir.h"
#include "core/errors.h"
#include "dem/bond_kernel.h"
#include "dem/scene/run_scene.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

RunSummary run_shipped(const std::string& scene, std::vector<std::string> sets) {
  SceneRunRequest r;
  r.scene = granlab::data_path("scenes/" + scene);
  r.sets = std::move(sets);
  return *run_scene(r);
}

double final_term(const RunSummary& s, std::vector<double> Ledger::*series) { return (s.final_energy.*series)[0]; }

// |balance error| / drive work of a run's summary, after checking that it broke bonds.
double relative_balance(const RunSummary& s) {
  EXPECT_GT(s.bonds_broken, 0u);
  EXPECT_TRUE(s.has_energy);
  EXPECT_GT(final_term(s, &Ledger::released), 0);
  EXPECT_GT(final_term(s, &Ledger::drive_work), 0);
  return std::abs(s.balance_error) / final_term(s, &Ledger::drive_work);
}

// The bound: 1e-3 of the work. The terms close to round-off (about 1e-11 of the work
// measured), so this leaves three orders of magnitude for other compilers and CPUs.
constexpr double kClosure = 1e-3;

}  // namespace

// Before the forces followed a break into the next kick, these missed by 3.7 % (damped)
// and 9.1 % (undamped) at dt_fraction 0.5.
TEST(LedgerThroughBreaks, LatticeTensionClosesDampedAndUndampedAtEveryStep) {
  for (const char* damping : {"damping.local=0.7", "damping.local=0"})
    for (const char* f : {"0.9", "0.5", "0.125"}) {
      const RunSummary j =
          run_shipped("lattice_tension.toml", {damping, std::string("time.dt_fraction=") + f, "time.steps=6000"});
      EXPECT_LT(relative_balance(j), kClosure) << damping << ", dt_fraction " << f;
    }
}

// A deposited sample crushed: breaks, broken pairs in frictional, damped contact, and local
// damping, each term of the ledger at work.
TEST(LedgerThroughBreaks, DepositedSampleWithContactsCloses) {
  for (const char* f : {"0.5", "0.125"}) {
    const RunSummary j = run_shipped("deposit_compression.toml", {std::string("time.dt_fraction=") + f,
                                                                      "time.steps=0", "time.duration_s=2.88e-4"});
    EXPECT_GT(final_term(j, &Ledger::contact_loss), 0) << f;
    EXPECT_GT(final_term(j, &Ledger::damping), 0) << f;
    EXPECT_LT(relative_balance(j), kClosure) << "dt_fraction " << f;
  }
}

// Crushed until nearly every bond is broken, its fragments sliding on one another for
// thousands of steps: friction booked as the spring energy a slip removes, not as the
// trapezoid of the friction force, missed by 0.8 % of the work here at 0.5.
TEST(LedgerThroughBreaks, CrushedDepositSlidingForLongCloses) {
  for (const char* f : {"0.5", "0.25"}) {
    const RunSummary j = run_shipped("deposit_compression.toml", {std::string("time.dt_fraction=") + f,
                                                                      "time.steps=0", "time.duration_s=4.6e-3"});
    EXPECT_GT(j.bonds_broken, 200u) << f;  // of 266: crushed
    EXPECT_GT(final_term(j, &Ledger::contact_onset), 0) << f;
    EXPECT_LT(relative_balance(j), kClosure) << "dt_fraction " << f;  // measured 4e-5
  }
}

// released_shadow is the jump of -dt^2/8 sum |F|^2/m at the breaks: second order in the step.
TEST(LedgerThroughBreaks, ShadowJumpFallsAsTheSquareOfTheStep) {
  auto jump = [](const char* f) {
    const RunSummary j = run_shipped("lattice_tension.toml", {std::string("time.dt_fraction=") + f,
                                                                  "time.steps=0", "time.duration_s=6.158e-4"});
    return final_term(j, &Ledger::released_shadow) / final_term(j, &Ledger::drive_work);
  };
  const double coarse = jump("0.125"), fine = jump("0.0625");
  ASSERT_GT(fine, 0);
  EXPECT_NEAR(coarse / fine, 4.0, 1.0);  // measured 3.9
}

TEST(StepAboveTheStableOne, RefusedWithoutAReasonAndNeverAResult) {
  for (const char* f : {"time.dt_fraction=1.2", "time.dt_fraction=1.5"}) {
    EXPECT_THROW(run_shipped("lattice_tension.toml", {f}), granlab::InputError) << f;
    for (const char* damping : {"damping.local=0.7", "damping.local=0"})
      EXPECT_THROW(run_shipped("lattice_tension.toml", {f, damping, "time.above_stable_reason=to watch it diverge"}),
                   granlab::UnstableError)
          << f << " " << damping;
  }
}

namespace {

// A test double of crack growth: breaks bond `bond` at `at_s`, and books its strain energy,
// or not (the term dropped), or changes it without telling the loop (the forces left stale).
enum class Booking { Right, DropReleased, HideChange };
BondEvolution break_one(std::size_t bond, double at_s, Booking booking) {
  BondEvolution ev;
  ev.update = [=, done = false](World& w, double t, EvolutionStep& out) mutable {
    if (done || t < at_s) return;
    done = true;
    Bonds& b = w.bonds;
    const BondStrain s = bond_strain(w.p, b, bond);
    const double U = 0.5 * (b.kn[bond] * s.u_n * s.u_n + b.ks[bond] * s.u_s * s.u_s + b.kr[bond] * s.dpsi * s.dpsi);
    if (booking != Booking::HideChange) out.changes.push_back({bond, b.kn[bond], b.ks[bond], b.kr[bond]});
    b.broken[bond] = 1;
    out.broke = 1;
    if (booking != Booking::DropReleased) out.released_J += U;
  };
  return ev;
}

// One bond's strain energy is about 1 % of the lattice's: a tolerance well below it.
constexpr double kTight = 1e-5;

RunResult ring_and_break(Booking booking, double tolerance) {
  World w = square_lattice(6, 6);
  randomise_velocities(w, 1e-2, 10.0, 5);
  const StableStep st = stable_step(w.p, w.bonds);
  RunOptions o;
  o.dt_s = 0.5 * st.dt_stable_s;
  o.steps = 4000;
  o.sample_every = 500;
  o.ledger_tolerance = tolerance;
  o.evolution = break_one(w.bonds.size() / 2, 1000 * o.dt_s, booking);
  return run(w, o, st);
}

}  // namespace

TEST(LedgerGuard, ABreakBookedRightCloses) {
  const RunResult r = ring_and_break(Booking::Right, kTight);
  const std::size_t k = r.ledger.kinetic.size() - 1;
  ASSERT_GT(r.ledger.released[k], 0);
  // Free ringing: no work, so the scale is the energy the lattice started with. The ringing
  // alone closes to about 1e-7 of it (the co-rotational bond is nonlinear at second order,
  // as in Conservation.ShadowEnergy...); the break adds nothing measurable.
  const double E0 = r.ledger.kinetic[0] + r.ledger.bond[0];
  EXPECT_LT(std::abs(r.ledger.balance_error(k)), 1e-6 * E0);
}

TEST(LedgerGuard, ADroppedTermOrStaleForcesStopTheRun) {
  for (Booking b : {Booking::DropReleased, Booking::HideChange}) {
    try {
      ring_and_break(b, kTight);
      ADD_FAILURE() << "a ledger missing a term ran to its end";
    } catch (const granlab::UnstableError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("energy ledger stopped closing"), std::string::npos) << m;
      EXPECT_NE(m.find("at step "), std::string::npos) << m;
      EXPECT_NE(m.find("time.ledger_tolerance"), std::string::npos) << m;
    }
    EXPECT_NO_THROW(ring_and_break(b, 0.0));  // tolerance 0: unchecked, as documented
  }
}
