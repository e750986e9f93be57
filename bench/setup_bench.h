// Setting up a large sample (`granlab bench`, part "setup"): the wall time of each stage from
// nothing to the first step of a square lattice (generation and bond search, memory order,
// stable step, bond colouring, the first force evaluation) and the memory it holds.
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::bench {

nlohmann::json setup_table(const std::vector<int>& sizes);

}  // namespace granlab::bench
