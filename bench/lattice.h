// The benchmarks' workload: a square lattice of about n_particles disks (R = 1 mm, surface
// gap 0.1 mm, 2650 kg/m3) bonded to its four neighbours, at rest. Each program sets its own
// motion on it.
#pragma once
#include "dem/world.h"

namespace granlab::bench {

dem::World square_lattice(int n_particles);  // side round(sqrt(n_particles))

}  // namespace granlab::bench
