// `granlab sweep` as a library call (docs/cli.md): every job of a table (sweep/table.h) run in
// job order, serially, side by side on threads (samples small enough that their kernels run on
// one thread) or spread over MPI ranks (ensemble/ensemble.h), a round of one job per rank and
// thread at a time. After each round rank 0 rewrites, each through a temporary and a rename,
//   OUT/sweep.h5   the log and the result: one row per job done (docs/cli.md lists the datasets)
//   OUT/sweep.csv  the same rows as text (numbers that read back to the same doubles)
// so a killed sweep leaves the rounds it finished, and rerunning it resumes after them. The
// files depend neither on the number of ranks nor on where a sweep was killed (wall times,
// in /wall_s only, aside).
//
// A job that fails (an unstable run, a result that is not finite, any error) is recorded with
// status 1, its kind and message, and NaN values; the sweep goes on, and a resumed sweep keeps
// the failure (--fresh reruns everything).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/table.h"

namespace granlab::sweep {

struct SweepRequest {
  std::string table;
  SweepTableOptions table_options;
  std::string out = "sweep";  // the folder of sweep.h5 and sweep.csv
  bool fresh = false;         // ignore and overwrite an existing log
};

std::string log_path(const std::string& out);  // OUT/sweep.h5
std::string csv_path(const std::string& out);  // OUT/sweep.csv

// One job done: where it stands in the table, and what it gave (a line of sweep.csv).
struct JobDone {
  Job job;
  bool ok = true;
  std::string reason;          // "kind: message" when it failed
  std::vector<double> values;  // one per column (sweep/laboratory.h); NaN when it failed
  double wall_s = 0;
};

struct SweepResult {
  SweepTable table;           // as read
  std::vector<JobDone> done;  // every job, in job order: those of the log, then those run
  nlohmann::json summary;     // granlab sweep --json
};

// Checks the outputs and the table, runs what the log does not hold, returns the summary and
// the table's rows as sweep.h5 and sweep.csv hold them.
SweepResult run_sweep(const SweepRequest& request);

}  // namespace granlab::sweep
