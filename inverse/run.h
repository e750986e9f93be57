// One inverse study from its file to its report (`granlab inverse`, docs/cli.md): load the
// study, resume its log, optimise (and validate), then, when asked, verify on fresh seeds
// and predict Table 1. Progress goes to stderr; the report is the returned JSON.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace granlab::inverse {

struct RunOptions {
  std::string study;           // the study file
  std::string log;             // HDF5 log; empty: default_log_path(study)
  bool fresh = false;          // ignore and overwrite an existing log
  bool predict_table1 = false; // also when the study sets predict_table1
  bool verify = false;         // also when the study names verify_seeds
};

// ./STEM.inverse.h5 for the study file STEM.toml.
std::string default_log_path(const std::string& study);

nlohmann::json run_inverse(const RunOptions& o);

}  // namespace granlab::inverse
