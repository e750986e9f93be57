// The paper's Table 1, run on a baseline scene (used by `table1` and `demo`).
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "dem/scene/scene.h"

namespace granlab::lab {

nlohmann::json load_paper_table1();
// One test's overrides (its "set" in data/paper/table1.json), each key of `rescale` taken
// relative to the paper's test 1: KEY=v becomes KEY=v / test1 * own, with (test1, own) =
// rescale[KEY], so "1/2 E_b" halves whatever bond modulus the run's own test 1 has.
std::vector<std::string> scaled_changes(const nlohmann::json& paper_case,
                                        const std::map<std::string, std::pair<double, double>>& rescale);
// `scene` with `sets` (a run's own overrides, then one test's `changes`); an InputError names
// the test and its changes.
dem::Scene load_case_scene(const std::string& scene, const std::vector<std::string>& sets, int test,
                           const std::vector<std::string>& changes);
// The baseline scene of Table 1: the paper's sample (data/scenes/paper_wave.toml).
std::string paper_table1_scene();
// Runs the six cases; writes Figs. 2-4 of test 1 into out_dir when it is not empty.
nlohmann::json run_table1(const std::string& scene, const std::string& out_dir, bool progress);

}  // namespace granlab::lab
