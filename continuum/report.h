// Machine-readable output of continuum runs (docs/cli.md: units in the keys), and the
// `granlab continuum LAW SCENE` run itself.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/wave_estimators.h"
#include "continuum/experiments.h"
#include "core/law.h"

namespace granlab::continuum {

// The law as the continuum reads it; `file` names where it came from.
nlohmann::json to_json(const Law& law, const std::string& file);
nlohmann::json to_json(const Scene& scene, const WaveRun& run);   // without the shared estimators
nlohmann::json to_json(const Scene& scene, const StaticRun& run);
// The shared estimators on a run's record, or {"error": why} when they cannot read it.
nlohmann::json estimators_json(const analysis::WaveRecord& record);

// Reads the law file and the scene (with its overrides), checks that the law is one the
// continuum can run, runs the scene's experiment and returns its JSON: the run, the law under
// "law" and, for wave tests, the shared estimators under "estimators" and the speed along the
// drive under "c_l_m_s" (P) or "c_s_m_s" (S). Progress on stderr.
// `frames`: an F.xmf path for ParaView frames of a wave run ("" for none).
nlohmann::json run_files(const std::string& law_path, const std::string& scene_path,
                         const std::vector<std::string>& overrides, const std::string& frames = "");

}  // namespace granlab::continuum
