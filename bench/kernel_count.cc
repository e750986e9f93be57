// A fixed amount of bond-kernel work for instruction counting, which Google Benchmark's
// adaptive iteration count cannot give: 10 coloured evaluations of a 100 x 100 square
// lattice (19 800 bonds), by the vector kernel (or the scalar loop with the argument
// "scalar"). Profile:
//     valgrind --tool=callgrind --toggle-collect='granlab::dem::add_bond_forces*' build/bench/kernel_count
// then instructions per bond update = "Collected" / (10 x 19 800). Valgrind has no AVX-512:
// under it the dispatch picks AVX2 at most.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench/lattice.h"
#include "dem/bond_kernel.h"

int main(int argc, char** argv) {
  using namespace granlab::dem;
  World w = granlab::bench::square_lattice(100 * 100);
  for (std::size_t k = 0; k < w.p.size(); ++k) w.p.x[k] += 1e-7 * std::sin(double(k));
  const BondSchedule s = colour_bonds(w.bonds, w.p.size());
  const BondKernel kernel = argc > 1 && std::strcmp(argv[1], "scalar") == 0 ? BondKernel::kScalar : BondKernel::kVector;
  const int evaluations = 10;
  for (int it = 0; it < evaluations; ++it) add_bond_forces(w.p, w.bonds, s, kernel);
  std::printf("%s kernel: %d evaluations of %zu bonds (%zu bond updates); fx[5] = %g\n", bond_kernel_target(kernel),
              evaluations, w.bonds.size(), evaluations * w.bonds.size(), w.p.fx[5]);
}
