// The ensemble's contract on one rank (the MPI cases are tests/mpi/ensemble_test.py): results
// in index order, a failing task recorded by kind while the rest run, nested calls.
#include "ensemble/ensemble.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/interrupt.h"
#include "core/threads.h"

namespace granlab::ensemble {
namespace {

TEST(Ensemble, EveryTaskRunsAndComesBackInIndexOrder) {
  const auto r = run_all(5, [](std::size_t i) { return std::vector<double>{double(i), 10.0 * double(i)}; });
  ASSERT_EQ(r.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_TRUE(r[i].ok);
    EXPECT_EQ(r[i].values, (std::vector<double>{double(i), 10.0 * double(i)}));
  }
}

TEST(Ensemble, AFailingTaskIsRecordedByKindAndTheOthersRun) {
  int ran = 0;
  const auto r = run_all(5, [&](std::size_t i) -> std::vector<double> {
    ++ran;
    if (i == 1) throw UnstableError("ran away");
    if (i == 2) throw InputError("bad key");
    if (i == 3) throw std::runtime_error("disk full");
    return {1.0};
  });
  EXPECT_EQ(ran, 5);
  EXPECT_TRUE(r[0].ok);
  EXPECT_EQ(r[1].kind, "unstable");
  EXPECT_EQ(r[1].message, "ran away");
  EXPECT_EQ(r[2].kind, "input");
  EXPECT_EQ(r[3].kind, "failed");
  EXPECT_TRUE(r[4].ok);
  EXPECT_THROW(rethrow(r[1]), UnstableError);
  EXPECT_THROW(rethrow(r[2]), InputError);
  EXPECT_NO_THROW(rethrow(r[0]));
}

TEST(Ensemble, AnInterruptionIsNotATaskFailure) {
  EXPECT_THROW(run_all(2, [](std::size_t) -> std::vector<double> { throw interrupt::Interrupted(15, "step 3"); }),
               interrupt::Interrupted);
}

TEST(Ensemble, NestedCallsRunInTheTasksProcess) {
  const auto r = run_all(3, [](std::size_t i) {
    const auto inner = run_all(4, [i](std::size_t k) { return std::vector<double>{double(i * 4 + k)}; });
    double sum = 0;
    for (const auto& x : inner) sum += x.values[0];
    return std::vector<double>{sum};
  });
  EXPECT_EQ(r[2].values[0], 8 + 9 + 10 + 11);
}

// Side by side on the threads: the same results in the same order as one after another, a
// failure recorded while the others run, an interruption still ends the call.
TEST(Ensemble, SideBySideOnThreadsGivesTheSameResultsInOrder) {
  const int saved_threads = threads::max_threads();
  threads::set_max_threads(2);
  auto task = [](std::size_t i) -> std::vector<double> {
    if (i == 3) throw UnstableError("ran away");
    double s = 0;
    for (int k = 1; k <= 20000 + int(i) * 1000; ++k) s += 1.0 / double(k);  // uneven work
    return {s, double(i)};
  };
  const Options side_by_side{true};
  const auto one = run_all(9, task);
  const auto two = run_all(9, task, side_by_side);
  EXPECT_THROW(run_all(
                   4,
                   [](std::size_t i) -> std::vector<double> {
                     if (i == 2) throw interrupt::Interrupted(2, "step 1");
                     return {1.0};
                   },
                   side_by_side),
               interrupt::Interrupted);
#ifdef _OPENMP
  EXPECT_TRUE(runs_side_by_side(side_by_side));
#endif
  EXPECT_FALSE(runs_side_by_side(Options{}));
  ASSERT_EQ(two.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(one[i].ok, two[i].ok);
    EXPECT_EQ(one[i].values, two[i].values);
  }
  EXPECT_EQ(two[3].kind, "unstable");
  threads::set_max_threads(saved_threads);
}

// Side by side means at the same time: each task records how many run at once and, until two
// have, waits (up to 5 s) for a second one; one after another, never more than one. The choice
// is the call's own: a call without it after one with it runs one after another again.
TEST(Ensemble, SideBySideTasksRunConcurrently) {
  const int saved_threads = threads::max_threads();
  threads::set_max_threads(2);
  std::atomic<int> active{0}, peak{0};
  bool wait_for_two = false;
  auto task = [&](std::size_t) -> std::vector<double> {
    const int now = ++active;
    for (int seen = peak.load(); now > seen && !peak.compare_exchange_weak(seen, now);) {
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (wait_for_two && peak.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    --active;
    return {1.0};
  };
  run_all(4, task);
  EXPECT_EQ(peak.load(), 1);  // one after another
  peak = 0;
  const Options side_by_side{true};
  wait_for_two = runs_side_by_side(side_by_side);
  run_all(4, task, side_by_side);
  const int peak_side_by_side = peak.load();
  peak = 0;
  wait_for_two = false;
  run_all(4, task);
  threads::set_max_threads(saved_threads);
#ifdef _OPENMP
  EXPECT_EQ(peak_side_by_side, 2);
#else
  EXPECT_EQ(peak_side_by_side, 1);
#endif
  EXPECT_EQ(peak.load(), 1);  // the earlier call's choice did not stay behind
}

TEST(Ensemble, OneRankWithoutALauncher) {
  EXPECT_EQ(size(), 1);
  EXPECT_TRUE(is_root());
  EXPECT_NO_THROW(require_same("anything", "never differs on one rank"));
}

}  // namespace
}  // namespace granlab::ensemble
