// A fixed amount of bond-kernel work for instruction counting, which Google Benchmark's
// adaptive iteration count cannot give: 10 coloured evaluations of a 100 x 100 square
// lattice (19 800 bonds). Profile:
//     valgrind --tool=callgrind --toggle-collect='granlab::dem::add_bond_forces*' build/bench/kernel_count
// then instructions per bond update = "Collected" / (10 x 19 800).
#include <cmath>
#include <cstdio>

#include "bench/lattice.h"
#include "dem/bond_kernel.h"

int main() {
  using namespace granlab::dem;
  World w = granlab::bench::square_lattice(100 * 100);
  for (std::size_t k = 0; k < w.p.size(); ++k) w.p.x[k] += 1e-7 * std::sin(double(k));
  const BondSchedule s = colour_bonds(w.bonds, w.p.size());
  const int evaluations = 10;
  for (int it = 0; it < evaluations; ++it) add_bond_forces(w.p, w.bonds, s);
  std::printf("%d evaluations of %zu bonds (%zu bond updates); fx[5] = %g\n", evaluations, w.bonds.size(),
              evaluations * w.bonds.size(), w.p.fx[5]);
}
