// Run time against error (`granlab bench`, parts "tradeoffs" and "continuum"): the time step,
// the sample size, the loading rate and the continuum mesh, each row marked on or off its
// Pareto front, with a plot per curve in `out` when it is not empty.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab::bench {

// Indices of the Pareto-optimal points (no other point is both faster and more accurate),
// fastest first.
std::vector<std::size_t> pareto(const std::vector<double>& time, const std::vector<double>& error);

nlohmann::json dt_tradeoff(const std::string& out, int reps);
nlohmann::json size_tradeoff(const std::string& out, int reps);
nlohmann::json rate_tradeoff(const std::string& out);
// The continuum's explicit kernel (rows returned) and its mesh trade-off (into `tradeoff`).
nlohmann::json continuum_bench(const std::string& out, bool quick, nlohmann::json& tradeoff);

}  // namespace granlab::bench
