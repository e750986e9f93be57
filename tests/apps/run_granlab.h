// Runs the granlab binary as a user would, for the command-level tests and the regression
// driver: arguments passed as they are (no shell), stdout and stderr kept apart.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace granlab::cli_test {

struct Result {
  int exit_code = -1;  // -1: killed by a signal or by the time limit
  bool timed_out = false;
  std::string out, err;
};

// Runs `binary args...` from `work_dir` with no standard input; after `limit_s` seconds the
// run is killed (a command that no longer checks its input first would otherwise run its
// whole pipeline inside a test meant to last a second).
Result run(const std::string& binary, const std::vector<std::string>& args, const std::filesystem::path& work_dir,
        double limit_s = 600);

// Runs `binary args...` (output discarded), sends it `sig` after `after_s` seconds, and returns
// its exit code (minus the signal's number when the signal killed it).
int interrupted_run(const std::string& binary, const std::vector<std::string>& args, int sig, double after_s);

// The arguments as one line for messages: granlab a b c.
std::string command_line(const std::vector<std::string>& args);

}  // namespace granlab::cli_test
