#include <cmath>
#include <mutex>
#include <set>
#include <vector>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "calibrate/simulation_cache.h"

namespace granlab::calibrate {
namespace {

// A functor that records where Ceres's central differences evaluate it.
struct Recorder {
  std::vector<std::vector<double>>* calls;
  bool operator()(const double* a, const double* b, double* r) const {
    calls->push_back({a[0], b[0]});
    r[0] = a[0] * a[0] + b[0];
    r[1] = a[0] - 3 * b[0];
    return true;
  }
};

TEST(SimulationCache, PredictsCeresCentralDifferencePoints) {
  for (const std::vector<double> x : {std::vector<double>{0.3, -2.5}, {0.0, 1e-12}}) {
    std::vector<std::vector<double>> calls;
    ceres::NumericDiffOptions nd;
    nd.relative_step_size = 0.02;
    ceres::NumericDiffCostFunction<Recorder, ceres::CENTRAL, 2, 1, 1> f(new Recorder{&calls}, ceres::TAKE_OWNERSHIP, 2,
                                                                         nd);
    const double* params[2] = {&x[0], &x[1]};
    double r[2], j0[2], j1[2];
    double* jac[2] = {j0, j1};
    ASSERT_TRUE(f.Evaluate(params, r, jac));
    ASSERT_EQ(calls.size(), 5u);
    EXPECT_EQ(calls[0], x);  // the centre first
    const std::vector<std::vector<double>> predicted = central_difference_points(x, 0.02);
    // Bit for bit: the cache finds Ceres's points only if they are the same doubles.
    EXPECT_EQ(std::vector<std::vector<double>>(calls.begin() + 1, calls.end()), predicted);
  }
}

TEST(SimulationCache, PrefetchesAtTheFirstPerturbedPointAndCountsRunsWhenAsked) {
  std::mutex m;
  std::multiset<double> computed;
  int runs = 0;
  using Cache = SimulationCache<double, double>;
  Cache cache(
      [&](const double& k) {
        std::lock_guard<std::mutex> lock(m);
        computed.insert(k);
        return Cache::Outcome{k > 0 ? std::optional<double>(2 * k) : std::nullopt, 1};
      },
      &runs);
  CentralDifferencePrefetch pf([&](const std::vector<std::vector<double>>& pts) {
    std::vector<double> keys;
    for (const auto& p : pts) keys.push_back(p[0]);
    cache.prefetch(keys);
  }, 0.1);
  auto ask = [&](double x) {
    pf.before({x});
    return cache(x);
  };
  EXPECT_EQ(*ask(1.0), 2.0);  // a centre alone: computed alone
  EXPECT_EQ(computed.size(), 1u);
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(*ask(1.1), 2.2);  // the first perturbed point: both are computed
  EXPECT_EQ(computed.size(), 3u);
  EXPECT_EQ(computed.count(0.9), 1u);
  EXPECT_EQ(runs, 2);         // the other one is not counted until it is asked for
  EXPECT_EQ(*ask(0.9), 1.8);
  EXPECT_EQ(computed.size(), 3u);
  EXPECT_EQ(runs, 3);
  EXPECT_EQ(*ask(1.0), 2.0);  // cached, counted once
  EXPECT_EQ(runs, 3);
  EXPECT_FALSE(ask(-5.0).has_value());  // a new centre that cannot be run
  EXPECT_EQ(runs, 4);
  EXPECT_EQ(computed.size(), 4u);
}

}  // namespace
}  // namespace granlab::calibrate
