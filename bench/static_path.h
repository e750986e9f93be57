// The static path's cost on the large Griffith samples (docs/physics.md section 6.2.1): the
// analysis, the reference factorisation, one crack started from the reference, a whole flat
// sweep over N = 1..25 on the threads, and, as the peer measured in the same run, the solver
// the static path used before (Eigen's simplicial LDL^T, one factorisation per solve) on the
// same cracked sample, with the two solutions' difference.
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::bench {

// One entry per --large-scale k of `scales`; `eigen_up_to` the largest k the peer is timed at.
nlohmann::json static_path_bench(const std::vector<int>& scales, int eigen_up_to);

}  // namespace granlab::bench
