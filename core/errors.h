// Error kinds that map to granlab's exit codes (docs/cli.md): bad input is 2, a run that became
// numerically unstable is 3. Everything else that escapes is 1, a result that failed its
// check (core/result_check.h) among them.
#pragma once
#include <stdexcept>
#include <string>

namespace granlab {

// Bad input: a message that names the file, the key, the value and what is allowed.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that went unstable: the message names the step, the likely cause, the stable step.
struct UnstableError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A computed result that is not finite or not physical (a negative strength, a law without
// the constants its fit is for): the message names the quantity and its value.
struct ResultError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An integer option outside [lo, hi], worded as granlab's own checks word it. The command
// line's option parser holds most ranges first, in its words; this is for the callers no
// parser has seen (the Python module).
inline void check_option_range(const std::string& option, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    throw InputError(option + ": value " + std::to_string(v) + " is out of range; allowed: " + std::to_string(lo) +
                     " to " + std::to_string(hi));
}

}  // namespace granlab
