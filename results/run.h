// The JSON of a run's summary (dem/scene/run_summary.h): `granlab run --json` and the Python
// module's run() (docs/cli.md, "granlab run"). Each dotted entry is a nested key.
#pragma once
#include <nlohmann/json.hpp>

#include "dem/scene/run_summary.h"

namespace granlab::results {

nlohmann::json to_json(const dem::RunSummary& s);

}  // namespace granlab::results
