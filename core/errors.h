// Error kinds that map to granlab's exit codes (docs/cli.md): bad input is 2, a run that became
// numerically unstable is 3. Everything else that escapes is 1.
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

}  // namespace granlab
