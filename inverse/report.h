// The JSON of an inverse study (the fields of `granlab inverse --json`, docs/cli.md): the
// answer, each target beside what was achieved, the validation stage's candidates.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "inverse/inverse.h"
#include "inverse/laboratories.h"
#include "inverse/study.h"

namespace granlab::inverse {

// Every output by its name, and E / rho in both conventions.
nlohmann::json outputs_json(const Outputs& y);
// One target at outputs y: quantity, target, achieved, relative_error, the convention when it
// has one and, with a tolerance, the tolerance and whether it is met. Callers add how the
// outputs scatter.
nlohmann::json target_json(const Target& t, const Outputs& y);
// Each target at one evaluation, with the standard error of its mean over the packings (null
// when unknown) and its weight.
nlohmann::json targets_json(const Study& s, const Evaluation& e);
nlohmann::json seeds_json(const SeedBlock& b);
// The free parameters by their scene keys.
nlohmann::json params_json(const Study& s, const std::vector<double>& x);
// The study's answer, its counts, and the validation stage when it ran; `log` is the log's path.
nlohmann::json result_json(const Study& s, const StudyResult& r, const std::string& log);

}  // namespace granlab::inverse
