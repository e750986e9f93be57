// The Griffith cache of a study (inverse/laboratories.h): a key computed once however many
// packings ask for it at once, different keys computed at the same time, a failure not kept.
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "inverse/laboratories.h"

namespace granlab::inverse {
namespace {

using Clock = std::chrono::steady_clock;

GriffithLabResult result_with(double K_Ic) {
  GriffithLabResult r;
  r.K_Ic_Pa_sqrt_m = K_Ic;
  r.bond_K_Ic_Pa_sqrt_m = 1;
  return r;
}

// Waits, up to 5 s, for `flag`; whether it came.
bool wait_for(const std::atomic<bool>& flag) {
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (!flag.load() && Clock::now() < until) std::this_thread::yield();
  return flag.load();
}

const GriffithCache::Key kA = {0.2, 1.0, 1.0, 1e-3, 0.0, 1010};
const GriffithCache::Key kB = {0.3, 1.0, 1.0, 1e-3, 0.0, 1010};

// Each key's computation, once started, waits for the other key's to start: a lock held
// through a computation would keep the second from starting until the first gave up waiting.
TEST(GriffithCache, DifferentKeysComputeAtTheSameTime) {
  GriffithCache cache;
  std::atomic<bool> a_started{false}, b_started{false};
  bool a_saw_b = false, b_saw_a = false;
  double a = 0, b = 0;
  // One key's computation: it says it started, then waits for the other's start.
  auto waiting = [](std::atomic<bool>& mine, const std::atomic<bool>& other, bool& saw, double K_Ic) {
    return [&mine, &other, &saw, K_Ic] {
      mine = true;
      saw = wait_for(other);
      return result_with(K_Ic);
    };
  };
  std::thread ta([&] { a = cache.get(kA, waiting(a_started, b_started, a_saw_b, 1.0)).K_Ic_Pa_sqrt_m; });
  std::thread tb([&] { b = cache.get(kB, waiting(b_started, a_started, b_saw_a, 2.0)).K_Ic_Pa_sqrt_m; });
  ta.join();
  tb.join();
  EXPECT_TRUE(a_saw_b);
  EXPECT_TRUE(b_saw_a);
  EXPECT_EQ(a, 1.0);
  EXPECT_EQ(b, 2.0);
}

// A second packing asks for the key while the first computes it: it waits for that result
// and does not compute it again; nor does a later call.
TEST(GriffithCache, OneKeyIsComputedOnceForEveryoneWhoAsks) {
  GriffithCache cache;
  std::atomic<int> computed{0};
  std::atomic<bool> started{false}, second_asking{false};
  double first = 0, second = 0;
  std::thread t1([&] {
    first = cache.get(kA, [&] {
                     ++computed;
                     started = true;
                     wait_for(second_asking);
                     std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the second is inside get
                     return result_with(3.0);
                   }).K_Ic_Pa_sqrt_m;
  });
  ASSERT_TRUE(wait_for(started));
  std::thread t2([&] {
    second_asking = true;
    second = cache.get(kA, [&] {
                      ++computed;
                      return result_with(4.0);
                    }).K_Ic_Pa_sqrt_m;
  });
  t1.join();
  t2.join();
  const double later = cache.get(kA, [&] {
                              ++computed;
                              return result_with(5.0);
                            }).K_Ic_Pa_sqrt_m;
  EXPECT_EQ(computed.load(), 1);
  EXPECT_EQ(first, 3.0);
  EXPECT_EQ(second, 3.0);
  EXPECT_EQ(later, 3.0);
}

TEST(GriffithCache, AFailedComputationIsNotKept) {
  GriffithCache cache;
  EXPECT_THROW(cache.get(kA, []() -> GriffithLabResult { throw std::runtime_error("no bond broke"); }),
               std::runtime_error);
  EXPECT_EQ(cache.get(kA, [] { return result_with(6.0); }).K_Ic_Pa_sqrt_m, 6.0);
}

}  // namespace
}  // namespace granlab::inverse
