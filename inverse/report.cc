#include "inverse/report.h"

#include <cmath>

namespace granlab::inverse {

namespace {

// A number, or null when it is not finite (JSON has no NaN).
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json validation_json(const Study& s, const StudyResult& r) {
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto& c = r.candidates[i];
    candidates.push_back({{"rank_on_training", i + 1},
                          {"parameters", params_json(s, c.training.x)},
                          {"training_objective", c.training.objective},
                          {"validation_objective", c.validation.objective},
                          {"chosen", c.training.x == r.best.x},
                          {"training_targets", targets_json(s, c.training)},
                          {"validation_targets", targets_json(s, c.validation)}});
  }
  return {{"seeds", seeds_json(r.validation.seeds)},
          {"candidates_asked", s.validate_candidates},
          {"objective", r.validation.objective},
          {"targets", targets_json(s, r.validation)},
          {"outputs", outputs_json(r.validation.y)},
          {"reached", r.reached},
          {"candidates", candidates},
          {"evaluations", r.validation_calls},
          {"runs", r.validation_runs},
          {"from_cache", r.validation_cache_hits}};
}

}  // namespace

nlohmann::json outputs_json(const Outputs& y) {
  nlohmann::json j;
  // An output the study's laboratory does not measure (K_Ic without a Griffith stage) is null.
  for (int i = 0; i < kNumOutputs; ++i) j[output_names()[i]] = number_or_null(y[i]);
  j["E_over_rho_paper_m2_s2"] = number_or_null(y[kEPaper] / y[kRhoBulk]);
  j["E_over_rho_physical_m2_s2"] = number_or_null(y[kEPhysical] / y[kRhoBulk]);
  return j;
}

nlohmann::json target_json(const Target& t, const Outputs& y) {
  nlohmann::json j = {{"quantity", quantity_name(t.quantity)},
                      {"target", t.value},
                      {"achieved", output_for(t, y)},
                      {"relative_error", relative_error(t, y)}};
  if (has_convention(t.quantity)) j["convention"] = t.paper_convention ? "paper" : "physical";
  if (t.tolerance >= 0) {
    j["tolerance"] = t.tolerance;
    j["reached"] = std::abs(relative_error(t, y)) <= t.tolerance;
  }
  return j;
}

nlohmann::json targets_json(const Study& s, const Evaluation& e) {
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : s.targets) {
    nlohmann::json j = target_json(t, e.y);
    j["standard_error"] = number_or_null(standard_error_for(t, e.se));
    j["weight"] = t.weight;
    targets.push_back(j);
  }
  return targets;
}

nlohmann::json seeds_json(const SeedBlock& b) {
  return {{"first", b.first}, {"last", b.first + b.count - 1}, {"packings", b.count}};
}

nlohmann::json params_json(const Study& s, const std::vector<double>& x) {
  nlohmann::json params = nlohmann::json::object();
  for (std::size_t i = 0; i < s.parameters.size(); ++i) params[s.parameters[i].key] = x[i];
  return params;
}

nlohmann::json result_json(const Study& s, const StudyResult& r, const std::string& log) {
  nlohmann::json j = {{"study", s.path},      {"title", s.title},
                      {"scene", s.scene},     {"algorithm", algorithm_name(s.algorithm)},
                      {"packings", s.packings}, {"fixed", s.fixed},
                      {"training_seeds", seeds_json(training_seeds(s))},
                      {"parameters", params_json(s, r.best.x)}, {"objective", r.best.objective},
                      {"targets", targets_json(s, r.best)},   {"outputs", outputs_json(r.best.y)},
                      {"reached", r.reached}, {"reached_on_training", r.reached_on_training},
                      {"reached_on", r.validated ? "validation seeds" : "training seeds"},
                      {"stop_reason", r.stop_reason},
                      {"evaluations", r.calls}, {"runs", r.runs},
                      {"from_cache", r.cache_hits}, {"resumed_from_log", r.resumed},
                      {"log", log},           {"wall_s", r.wall_s}};
  if (r.validated) j["validation"] = validation_json(s, r);
  j["failed_evaluations"] = r.failed;
  if (r.network_started) j["network_start"] = network_start_json(s, r.network_start);
  return j;
}

}  // namespace granlab::inverse
