// The limits a scene is held to before anything is allocated (docs/cli.md, "Size limits"),
// shared by the DEM and the continuum scenes: a [limits] table with memory_gib and steps.
// A scene that would exceed one is bad input; the message gives the estimate and the key that
// raises the limit, so a 1e10-particle lattice or a 1e13-step run is refused in milliseconds
// instead of ending in std::bad_alloc after minutes. What a scene will hold is estimated by
// its solver (dem/scene/size_estimate.h, continuum/scene.h).
#pragma once
#include <string>

#include "core/toml_input.h"

namespace granlab {

struct SizeLimits {
  double memory_bytes;  // limits.memory_gib; default: half the machine's physical memory
  double steps = 1e9;   // limits.steps
  SizeLimits();
};

// Reads the optional [limits] table of `top`.
SizeLimits read_limits(input::TableReader& top);

// "2.5 GiB", "20 MiB"; "1e+13".
std::string memory_text(double bytes);
std::string count_text(double v);

// InputError "SOURCE needs WHAT; limit: L (key 'limits.memory_gib', ...); raise it with ...".
void check_memory(double bytes, const std::string& what, const SizeLimits& limits, const std::string& source,
                  const std::string& otherwise);
// The number of steps, checked as a double before it becomes a count.
void check_steps(double steps, double dt_s, const SizeLimits& limits, const std::string& source);

}  // namespace granlab
