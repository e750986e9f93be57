// The paper's Table 1, run on a baseline scene (used by `table1` and `demo`).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace granlab::lab {

nlohmann::json load_paper_table1();
// The baseline scene of Table 1: the paper's sample (data/scenes/paper_wave.toml).
std::string paper_table1_scene();
// Runs the six cases; writes Figs. 2-4 of test 1 into out_dir when it is not empty.
nlohmann::json run_table1(const std::string& scene, const std::string& out_dir, bool progress);

}  // namespace granlab::lab
