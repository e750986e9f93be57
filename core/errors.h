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

}  // namespace granlab
