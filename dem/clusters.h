// The clusters of particles that bonds join: a label per particle, equal for two particles
// exactly when a path of counted bonds joins them (union-find with path halving). The label
// is the smallest particle index of the cluster. Used to drop loose clusters from a cut
// sample (dem/trim.h) and to find the floating clusters of a window (network/).
#pragma once
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "dem/state.h"

namespace granlab::dem {

// `counts(k)` says whether bond k joins its two particles (e.g. intact, between free ones).
template <class Counts>
std::vector<std::int32_t> bond_clusters(std::size_t n, const Bonds& b, Counts&& counts) {
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::int32_t k) {
    while (parent[std::size_t(k)] != k) k = parent[std::size_t(k)] = parent[std::size_t(parent[std::size_t(k)])];
    return k;
  };
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!counts(k)) continue;
    const std::int32_t a = root(b.i[k]), c = root(b.j[k]);
    if (a != c) parent[std::size_t(std::max(a, c))] = std::min(a, c);
  }
  for (std::size_t k = 0; k < n; ++k) parent[k] = root(std::int32_t(k));
  return parent;
}

}  // namespace granlab::dem
