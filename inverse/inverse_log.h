// The HDF5 log of an inverse study: one row per evaluation that ran.
//   /parameters [n x p]  scene values, attribute "keys" (newline-separated)
//   /outputs    [n x m]  attribute "names" (output_names(), laboratories.h)
//   /standard_error [n x m]  of each mean over its packings (NaN: unknown)
//   /objective  [n], /wall_s [n]
//   /stage      [n]      0 training, 1 validation (inverse.h)
//   /seeds      [n x 2]  first seed, number of packings averaged
//   /failed     [n]      1 when a packing failed; attribute "reasons" (a line per row, "" if ran)
//   (logs without /stage are read as training rows of unknown seeds and standard errors)
//   root attributes "fingerprint" (study_fingerprint) and "study" (the study file).
// Written to FILE.tmp.PID and renamed over FILE, so an interruption leaves the previous
// complete log, never a torn one.
#pragma once
#include <string>
#include <vector>

#include "inverse/inverse.h"

namespace granlab::inverse {

struct InverseLog {
  std::string fingerprint, study;
  std::vector<std::string> keys;
  std::vector<Evaluation> evaluations;
};

void write_inverse_log(const std::string& path, const InverseLog& log);
// Throws InputError when the file is not an inverse log.
InverseLog read_inverse_log(const std::string& path);

}  // namespace granlab::inverse
