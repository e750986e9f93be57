// Resident memory over many vector-kernel calls in one process, as the Python module and the
// inverse studies make them: each call on a sample of its own (sizes cycling between two
// blocked lattices), with a schedule made for it and dropped after it. The kernel's scratch
// belongs to the schedule (dem/bond_kernel.h, BondWorkspace), so the resident memory after the
// calls is the process's before them plus what the allocator keeps, whatever the call count.
//     build/bench/kernel_memory [calls (1000)] [threads (all)]
// prints VmRSS (kB, /proc/self/status) before the first call, after it, every 100 calls and
// at the end. It needs only dem/state.cc and the two kernel sources, so it also builds by hand
// against another version of them (docs/sanitizers.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/threads.h"
#include "dem/bond_kernel.h"

using namespace granlab::dem;

namespace {

long rss_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

// A rows x cols square lattice of unit-spaced disks bonded to their right and upper
// neighbours, slightly displaced and turned so that every bond is loaded.
void lattice(int rows, int cols, Particles& p, Bonds& b) {
  p = Particles{};
  b = Bonds{};
  const double r = 0.5;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) p.add(x + 1e-3 * std::sin(x + 3.0 * y), y + 1e-3 * std::cos(2.0 * x - y), r, 1.0);
  for (std::size_t k = 0; k < p.size(); ++k) p.phi[k] = 1e-3 * std::sin(0.7 * double(k));
  auto bond = [&](int i, int j, double angle) {
    b.i.push_back(i), b.j.push_back(j), b.d0.push_back(1.0), b.theta0.push_back(angle), b.theta.push_back(angle);
    b.ux.push_back(std::cos(angle)), b.uy.push_back(std::sin(angle));
    b.b.push_back(0.4 * r), b.c.push_back(0.0), b.c0.push_back(0.0);
    b.kn.push_back(1e6), b.ks.push_back(4e5), b.kr.push_back(1e2), b.broken.push_back(0);
  };
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const int k = y * cols + x;
      if (x + 1 < cols) bond(k, k + 1, 0.0);
      if (y + 1 < rows) bond(k, k + cols, M_PI / 2);
    }
}

}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 1000;
  if (argc > 2) granlab::threads::set_max_threads(std::atoi(argv[2]));
  // Two sizes above kBlockFromParticles: the blocked schedule, on the threads.
  Particles small_p, large_p;
  Bonds small_b, large_b;
  lattice(100, 110, small_p, small_b);
  lattice(150, 140, large_p, large_b);
  std::printf("threads %d, %zu and %zu particles, %d calls\n", granlab::threads::max_threads(), small_p.size(),
              large_p.size(), calls);
  std::printf("rss_kb before %ld\n", rss_kb());
  double check = 0;
  for (int c = 0; c < calls; ++c) {
    const bool large = c % 2 == 1;
    Particles p = large ? large_p : small_p;
    Bonds b = large ? large_b : small_b;
    const BondSchedule s = schedule_bonds(b, p.size());
    add_bond_forces(p, b, s);
    check += p.fx[p.size() / 2];
    if (c == 0 || (c + 1) % 100 == 0) std::printf("rss_kb after %d %ld\n", c + 1, rss_kb());
  }
  std::printf("checksum %.17g\n", check);
  return 0;
}
