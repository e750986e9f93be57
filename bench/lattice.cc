#include "bench/lattice.h"

#include <cmath>

#include "dem/scene/scene.h"

namespace granlab::bench {

dem::World square_lattice(int n_particles) {
  const int side = int(std::lround(std::sqrt(double(n_particles))));
  dem::World w;
  dem::build_lattice(w, {dem::LatticeKind::kSquare, side, side, 1e-4}, 1e-3, 2650.0);
  dem::bond_pairs_within(w, 1.5e-4);
  return w;
}

}  // namespace granlab::bench
