// Machine-readable output of continuum runs (cli.md: units in the keys).
#pragma once
#include <nlohmann/json.hpp>

#include "continuum/experiments.h"

namespace granlab::continuum {

nlohmann::json to_json(const Law& law);
nlohmann::json to_json(const Scene& scene, const WaveRun& run);   // without the shared estimators
nlohmann::json to_json(const Scene& scene, const StaticRun& run);

}  // namespace granlab::continuum
