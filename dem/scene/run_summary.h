// What `granlab run --json` reports of a run (docs/cli.md, "granlab run"), for the command and
// the Python module alike: the sample, the step, the stable-step analysis, the counts, and the
// energy ledger's last sample.
#pragma once
#include <nlohmann/json.hpp>

#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem {

nlohmann::json run_summary(const Scene& sc, const World& w, const StableStep& st, const RunOptions& o,
                           const RunResult& r);

}  // namespace granlab::dem
