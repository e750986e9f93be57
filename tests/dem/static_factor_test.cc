// The static path's factor (dem/static/static_factor.h): its low-rank updates, the shared reference
// factor and the singularity test, each against a factorisation made afresh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/threads.h"
#include "dem/labs/griffith.h"
#include "dem/static/static_factor.h"
#include "dem/static/static_network.h"

using namespace granlab::dem;

namespace {

// 50 x 101 disks (5050 particles, 15 150 free dofs), bottom row fixed, top row pulled.
World sample() { return build_tensile_sample(large_spec(0)); }

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

// u from a factorisation of the current network alone (its own analysis, no reference).
Eigen::VectorXd fresh_solution(const World& w) {
  const StaticLoading load = tensile_loading(w);
  const StaticAnalysis a(w.p, w.bonds, load);
  StaticFactor f(a, w.p, w.bonds, load);
  EXPECT_TRUE(f.ok());
  EXPECT_EQ(f.factorisations(), 1u);
  return f.solve(w.p, w.bonds);
}

int id(int row, int col) { return row * large_spec(0).columns + col; }

// The sample, its loading, their analysis and a factor of the intact network.
struct Factored {
  World w = sample();
  StaticLoading load = tensile_loading(w);
  StaticAnalysis a{w.p, w.bonds, load};
  StaticFactor f{a, w.p, w.bonds, load};
};

// `edit` changes bond k of w (its stiffnesses or its break), and the factor is told.
template <class Edit>
void change(World& w, StaticFactor& f, std::size_t k, Edit&& edit) {
  const double kn0 = w.bonds.kn[k], ks0 = w.bonds.ks[k], kr0 = w.bonds.kr[k];
  edit(w.bonds);
  f.change_bond(w.p, w.bonds, k, kn0, ks0, kr0);
}

}  // namespace

// 100 events, one solve after each (so each is its own update): 80 bonds softened in all
// three stiffnesses, 20 broken, among them the four bonds of one interior particle, which is
// then held by the stand-in diagonal. Tolerance 1e-10 of the largest displacement: the updates
// are backward stable, and the difference measured is at 1e-13.
TEST(StaticFactor, HundredUpdatesMatchAFreshFactorisation) {
  Factored s;
  World& w = s.w;
  StaticFactor& f = s.f;
  ASSERT_TRUE(f.ok());
  std::vector<std::size_t> events;
  for (int q : {id(20, 50) - 1, id(20, 50) + 1, id(19, 50), id(21, 50)}) events.push_back(find_bond(w, id(20, 50), q));
  std::mt19937 rng(7);
  while (events.size() < 100) {
    const std::size_t k = rng() % w.bonds.size();
    if (std::find(events.begin(), events.end(), k) == events.end()) events.push_back(k);
  }
  for (std::size_t e = 0; e < events.size(); ++e) {
    const std::size_t k = events[e];
    change(w, f, k, [&](Bonds& b) {
      if (e < 4 || e % 5 == 0) {
        b.broken[k] = 1;
      } else {
        b.kn[k] *= 0.6;
        b.ks[k] *= 0.7;
        b.kr[k] *= 0.5;
      }
    });
    ASSERT_TRUE(f.ok()) << "event " << e;
    f.solve(w.p, w.bonds);
  }
  const Eigen::VectorXd u = f.solve(w.p, w.bonds);
  EXPECT_EQ(f.factorisations(), 1u) << "the events must have gone in as updates";
  EXPECT_GT(f.updates(), 250u);  // up to 3 per event, fewer where a bond ends on a held row
  const Eigen::VectorXd u0 = fresh_solution(w);
  EXPECT_LE(max_abs(u - u0), 1e-10 * max_abs(u0));
  EXPECT_LT(f.last_residual(), 1e-12);
  // The isolated particle stays at rest, to the round-off the downdates leave in its column.
  for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(u[3 * id(20, 50) + c]), 1e-12 * max_abs(u0));
}

// A crack of 25 bonds started from the intact sample's factor equals a factorisation of the
// cracked sample; the start costs no factorisation.
TEST(StaticFactor, CopyOfTheReferenceMatchesAFreshFactorisation) {
  const GriffithSpec s = large_spec(0);
  World w = sample();
  const StaticLoading load = tensile_loading(w);
  StaticAnalysis a(w.p, w.bonds, load);
  a.factorise_reference(w.p, w.bonds);
  sever(w, crack_bonds(w, s, CrackSet::Flat, 25));
  StaticFactor f(a, w.p, w.bonds, load);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.factorisations(), 0u);
  EXPECT_EQ(f.updates(), 75u);  // three stiffnesses per severed bond
  const Eigen::VectorXd u = f.solve(w.p, w.bonds), u0 = fresh_solution(w);
  EXPECT_EQ(f.factorisations(), 0u) << "the residual guard must not have needed a factorisation";
  EXPECT_LE(max_abs(u - u0), 1e-10 * max_abs(u0));
}

// Three cracks in a row on one workspace, each through its events to the first break (so the
// working factor was updated and downdated): each starts in the same memory, restored from
// the reference, and gives the events and loads of a fresh copy of the reference bit for bit.
TEST(StaticFactor, CracksInARowReuseTheWorkspaceBitForBit) {
  const GriffithSpec s = large_spec(0);
  const World intact = sample();
  const StaticLoading load = tensile_loading(intact);
  StaticAnalysis a(intact.p, intact.bonds, load);
  a.factorise_reference(intact.p, intact.bonds);
  StaticWorkspace ws;
  const void* values = nullptr;
  for (const StrengthCase& c : {StrengthCase{CrackSet::Flat, 25}, {CrackSet::Irregular, 12}, {CrackSet::Flat, 3}}) {
    World w = intact, w0 = intact;
    sever(w, crack_bonds(w, s, c.set, c.n_bonds));
    sever(w0, crack_bonds(w0, s, c.set, c.n_bonds));
    const StaticResult r = run_static_events(w, load, CrackLaw{}, {}, &a, &ws);
    const StaticResult r0 = run_static_events(w0, load, CrackLaw{}, {}, &a);
    if (!values) values = ws.factor_values();
    EXPECT_EQ(ws.factor_values(), values) << "crack " << c.n_bonds << " must reuse the working factor";
    EXPECT_EQ(ws.factor_allocations(), 1u);
    ASSERT_GT(r.events.size(), 0u);
    ASSERT_EQ(r.events.size(), r0.events.size());
    for (std::size_t e = 0; e < r.events.size(); ++e) {
      EXPECT_EQ(r.events[e].bond, r0.events[e].bond);
      EXPECT_EQ(r.events[e].load, r0.events[e].load);
      EXPECT_EQ(r.events[e].reaction_y_N_m, r0.events[e].reaction_y_N_m);
    }
    EXPECT_EQ(r.first_break_reaction_N_m, r0.first_break_reaction_N_m);
    EXPECT_EQ(r.solves, r0.solves);
  }
  // One solve on the workspace against one on a fresh copy, entry by entry.
  World w = intact;
  sever(w, crack_bonds(w, s, CrackSet::Connected, 20));
  StaticFactor f(a, w.p, w.bonds, load, &ws), f0(a, w.p, w.bonds, load);
  ASSERT_TRUE(f.ok() && f0.ok());
  const Eigen::VectorXd u = f.solve(w.p, w.bonds), u0 = f0.solve(w.p, w.bonds);
  for (Eigen::Index d = 0; d < u.size(); ++d) ASSERT_EQ(u[d], u0[d]) << "dof " << d;
  EXPECT_EQ(ws.factor_values(), values);
  EXPECT_THROW(StaticFactor(a, w.p, w.bonds, load, &ws), std::logic_error) << "one factor at a time";
}

// A workspace that held a factor of another sample, or a new factorisation (supernodal), gets
// a new copy of the reference, with the same solution.
TEST(StaticFactor, WorkspaceOfAnotherKindIsCopiedAfresh) {
  StaticWorkspace ws;
  const World small = build_tensile_sample(paper_spec());
  const StaticLoading small_load = tensile_loading(small);
  const StaticAnalysis small_a(small.p, small.bonds, small_load);
  {
    StaticFactor g(small_a, small.p, small.bonds, small_load, &ws);  // no reference: factorised
    ASSERT_TRUE(g.ok());
  }
  Factored s;
  s.a.factorise_reference(s.w.p, s.w.bonds);
  sever(s.w, crack_bonds(s.w, large_spec(0), CrackSet::Flat, 9));
  StaticFactor f(s.a, s.w.p, s.w.bonds, s.load, &ws);
  EXPECT_EQ(ws.factor_allocations(), 1u);
  ASSERT_TRUE(f.ok());
  const Eigen::VectorXd u = f.solve(s.w.p, s.w.bonds), u0 = fresh_solution(s.w);
  EXPECT_LE(max_abs(u - u0), 1e-10 * max_abs(u0));
}

// A 2 x 2 block cut loose from the rest: K becomes singular, and the downdates say so as a
// factorisation of the cut sample does.
TEST(StaticFactor, LooseBlockIsSingularThroughUpdatesAndAfresh) {
  Factored s;
  World& w = s.w;
  StaticFactor& f = s.f;
  ASSERT_TRUE(f.ok());
  const int r0 = 20, c0 = 50;
  std::vector<std::size_t> cut;
  for (int d = 0; d < 2; ++d) {
    cut.push_back(find_bond(w, id(r0 + d, c0 - 1), id(r0 + d, c0)));
    cut.push_back(find_bond(w, id(r0 + d, c0 + 1), id(r0 + d, c0 + 2)));
    cut.push_back(find_bond(w, id(r0 - 1, c0 + d), id(r0, c0 + d)));
    cut.push_back(find_bond(w, id(r0 + 1, c0 + d), id(r0 + 2, c0 + d)));
  }
  for (std::size_t k : cut) change(w, f, k, [&](Bonds& b) { b.broken[k] = 1; });
  EXPECT_FALSE(f.ok());
  EXPECT_EQ(f.factorisations(), 1u) << "the cut must have gone in as downdates";
  StaticFactor fresh(s.a, w.p, w.bonds, s.load);
  EXPECT_FALSE(fresh.ok());
}

TEST(StaticFactor, RefusesAnAnalysisOfAnotherGeometry) {
  const World w = sample(), other = build_tensile_sample(paper_spec());
  const StaticAnalysis a(w.p, w.bonds, tensile_loading(w));
  EXPECT_THROW(StaticFactor(a, other.p, other.bonds, tensile_loading(other)), std::invalid_argument);
}

// The sweep's shared reference and threads give static_strength's answers: the same to
// round-off, and bit for bit on one and on two threads.
TEST(StaticFactor, SweepOnThreadsMatchesSingleStrengths) {
  const GriffithSpec s = large_spec(0);
  const std::vector<StrengthCase> cases{{CrackSet::Flat, 0}, {CrackSet::Flat, 7}, {CrackSet::Irregular, 12},
                                        {CrackSet::Connected, 20}};
  const int threads = granlab::threads::max_threads();
  granlab::threads::set_max_threads(1);
  const std::vector<StrengthResult> one = static_strengths(s, cases, CrackLaw{});
  granlab::threads::set_max_threads(2);
  const std::vector<StrengthResult> two = static_strengths(s, cases, CrackLaw{});
  granlab::threads::set_max_threads(threads);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const StrengthResult alone = static_strength(s, cases[c].set, cases[c].n_bonds, CrackLaw{});
    EXPECT_EQ(one[c].strength_Pa, two[c].strength_Pa) << "case " << c;
    EXPECT_EQ(one[c].first_bond, alone.first_bond) << "case " << c;
    EXPECT_NEAR(one[c].strength_Pa, alone.strength_Pa, 1e-12 * alone.strength_Pa) << "case " << c;
  }
}
