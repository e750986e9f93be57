// What a DEM run will hold and how long it will step, estimated from the scene before
// anything is allocated, and held to the scene's limits (core/size_limits.h).
//
// The memory model counts the arrays the code allocates (docs/results.md, "Size estimates",
// compares it with measured peak memory): per particle the state (15 doubles and a group
// index), per bond its state (11 doubles, two indices, a flag), the linearised stiffness of
// the stable step (docs/physics.md section 5: 3 x 3 blocks, as triplets and compressed), and
// the eigen-solver's workspace (a dense matrix up to 1800 unknowns, else the Lanczos basis of
// 151 vectors of 3N numbers).
#pragma once
#include <string>

#include "core/size_limits.h"

namespace granlab::dem {

struct Scene;
struct World;
struct RunOptions;

struct SetupEstimate {
  double particles = 0, bonds = 0;  // bonds: the most the packing can hold
  double bytes = 0;                 // peak while the world is built and its stable step found
};

struct RunEstimate {
  double steps = 0, samples = 0;
  double bytes = 0;                 // the world, a copy for the output, and the sampled histories
  double seconds_one_thread = 0;    // at about 80 ns per particle and step (docs/results.md)
};

SetupEstimate estimate_setup(const Scene& sc);
RunEstimate estimate_run(const World& w, const RunOptions& o);

// InputError naming `source`, the estimate and the key that raises the limit.
void check_setup(const SetupEstimate& e, const SizeLimits& limits, const std::string& source);
void check_run(const RunEstimate& e, const SizeLimits& limits, const std::string& source);

// "N particles, up to B bonds, about X MiB" and "S steps (K samples), about X MiB and T s on one thread".
std::string describe(const SetupEstimate& e);
std::string describe(const RunEstimate& e);

}  // namespace granlab::dem
