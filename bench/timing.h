// The median wall time of repeated runs: robust to the odd run a shared machine slows down.
#pragma once
#include <algorithm>
#include <chrono>
#include <vector>

namespace granlab::bench {

template <typename F>
double median_seconds(int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace granlab::bench
