#include "bench/setup_bench.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "bench/lattice.h"
#include "dem/bond_kernel.h"
#include "dem/reorder.h"
#include "dem/stable_step.h"

namespace granlab::bench {

namespace {

// The resident set now (bytes), from /proc/self/statm; 0 where there is none.
double resident_bytes() {
  std::ifstream f("/proc/self/statm");
  double pages_total = 0, pages_resident = 0;
  if (!(f >> pages_total >> pages_resident)) return 0;
  return pages_resident * double(sysconf(_SC_PAGESIZE));
}

double seconds_since(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

}  // namespace

// One run per size (a setup is seconds long at 1e6 particles, and it is the cold path):
// the stages a scene's run goes through, in its order, and the resident memory they leave.
nlohmann::json setup_table(const std::vector<int>& sizes) {
  nlohmann::json rows = nlohmann::json::array();
  for (int n : sizes) {
    const double rss0 = resident_bytes();
    auto t = std::chrono::steady_clock::now();
    const auto t0 = t;
    dem::World w = square_lattice(n);
    const double build = seconds_since(t);
    if (w.p.size() >= dem::kReorderFromParticles) dem::reorder_world(w, dem::hilbert_order(w.p));
    const double reorder = seconds_since(t);
    const dem::StableStep st = dem::stable_step(w.p, w.bonds);
    const double stable = seconds_since(t);
    const dem::BondSchedule sched = dem::colour_bonds(w.bonds, w.p.size());
    dem::add_bond_forces(w.p, w.bonds, sched);
    const double first = seconds_since(t);
    const double total = std::chrono::duration<double>(t - t0).count();
    const double held = (resident_bytes() - rss0) / double(w.p.size());
    rows.push_back({{"particles", w.p.size()}, {"bonds", w.bonds.size()}, {"stable_step_method", st.method},
                    {"build_and_bond_s", build}, {"memory_order_s", reorder}, {"stable_step_s", stable},
                    {"colour_and_first_forces_s", first}, {"to_first_step_s", total},
                    {"resident_bytes_per_particle", held}});
    std::fprintf(stderr,
                 "  %8zu particles: %.2f s to the first step (build and bonds %.2f, order %.2f, stable step %.2f, "
                 "colours and forces %.2f), %.0f bytes per particle held\n",
                 w.p.size(), total, build, reorder, stable, first, held);
  }
  return rows;
}

}  // namespace granlab::bench
