// What one job of a sweep runs and records: the wave laboratory (dem/labs/wave_lab.h) or the scene
// as `granlab run` runs it (dem/scene/run_scene.h), reduced to a fixed list of numbers.
#pragma once
#include <string>
#include <vector>

#include "sweep/table.h"

namespace granlab::sweep {

// The columns a laboratory's jobs record, in order (units in the names).
const std::vector<std::string>& columns_of(Laboratory l);

// Runs one job; throws what the run throws (UnstableError for an unstable run, ...).
std::vector<double> run_job(const SweepTable& t, const Job& j);

}  // namespace granlab::sweep
