// A simulation behind a Ceres fit, remembered by its input, and the points at which Ceres's
// central differences will ask for it, so that they run side by side.
//
// ceres::NumericDiffCostFunction with CENTRAL evaluates the functor at the centre x and, for
// each parameter j, at x_j + delta_j and x_j - delta_j with (ceres/internal/numeric_diff.h)
//
//     delta_j = max(sqrt(eps), |x_j| relative_step).
//
// When the functor is asked for the first of those points of the centre it last saw, Ceres is
// building the Jacobian there: the other points are computed then, side by side on the threads
// (core/parallel.h), and Ceres's later calls find them in the cache. A centre alone (a trial
// step, which Ceres may reject) is computed alone. Each point is computed as it would be by
// itself, so the readings and the fit are bit for bit those of one evaluation after another; a
// point is counted as a run when Ceres first asks for it, so the fits' run counts do not
// change either.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "core/parallel.h"

namespace granlab::calibrate {

// The points other than x at which Ceres's central differences evaluate, in its order.
inline std::vector<std::vector<double>> central_difference_points(const std::vector<double>& x, double relative_step) {
  std::vector<std::vector<double>> out;
  const double min_step = std::sqrt(std::numeric_limits<double>::epsilon());
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double delta = std::max(min_step, std::fabs(x[j]) * relative_step);
    std::vector<double> p = x;
    p[j] = x[j] + delta;
    out.push_back(p);
    p[j] = x[j] - delta;
    out.push_back(p);
  }
  return out;
}

template <class Key, class Value>
class SimulationCache {
 public:
  struct Outcome {
    std::optional<Value> value;  // nothing: the point cannot be run, or its run failed
    int runs = 0;                // simulations it took (counted when first asked for)
  };
  using Compute = std::function<Outcome(const Key&)>;

  SimulationCache(Compute compute, int* runs) : compute_(std::move(compute)), runs_(runs) {}

  std::optional<Value> operator()(const Key& k) {
    auto it = cache_.find(k);
    if (it == cache_.end()) it = cache_.emplace(k, Entry{compute_(k), false}).first;
    if (!it->second.counted) *runs_ += it->second.outcome.runs, it->second.counted = true;
    return it->second.outcome.value;
  }

  // Computes the keys not yet cached, side by side; the results wait in the cache. A key whose
  // computation throws is left out (it throws again if it is ever asked for).
  void prefetch(const std::vector<Key>& keys) {
    std::vector<Key> todo;
    for (const Key& k : keys)
      if (!cache_.count(k) && std::find(todo.begin(), todo.end(), k) == todo.end()) todo.push_back(k);
    const std::vector<std::optional<Outcome>> got =
        parallel::map<std::optional<Outcome>>(todo.size(), [&](std::size_t i) -> std::optional<Outcome> {
          try {
            return compute_(todo[i]);
          } catch (...) {
            return std::nullopt;
          }
        });
    for (std::size_t i = 0; i < todo.size(); ++i)
      if (got[i]) cache_.emplace(todo[i], Entry{*got[i], false});
  }

 private:
  struct Entry {
    Outcome outcome;
    bool counted;
  };
  Compute compute_;
  int* runs_;
  std::map<Key, Entry> cache_;
};

// Watches a functor's calls: at the first central-difference point of the last centre, hands
// all of that centre's points to `fetch` (which maps them to the simulation's inputs and
// prefetches them).
class CentralDifferencePrefetch {
 public:
  using Fetch = std::function<void(const std::vector<std::vector<double>>&)>;
  CentralDifferencePrefetch(Fetch fetch, double relative_step)
      : fetch_(std::move(fetch)), relative_step_(relative_step) {}

  void before(const std::vector<double>& x) {
    if (x == centre_) return;
    const std::vector<std::vector<double>> points = central_difference_points(centre_, relative_step_);
    if (std::find(points.begin(), points.end(), x) == points.end()) {
      centre_ = x;  // a new centre: computed alone
      fetched_ = false;
    } else if (!fetched_) {
      fetch_(points);
      fetched_ = true;
    }
  }

 private:
  Fetch fetch_;
  double relative_step_;
  std::vector<double> centre_;
  bool fetched_ = false;
};

}  // namespace granlab::calibrate
