#include "bench/kernels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>

#include "bench/lattice.h"
#include "bench/timing.h"
#include "core/threads.h"
#include "dem/bond_kernel.h"
#include "dem/crack_growth.h"
#include "dem/reorder.h"
#include "dem/scene/scene.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"

namespace granlab::bench {

namespace {

// The lattice with a small smooth velocity field, so that every bond carries a force.
dem::World moving_lattice(int n_particles) {
  dem::World w = square_lattice(n_particles);
  for (std::size_t k = 0; k < w.p.size(); ++k) w.p.vx[k] = 1e-4 * std::sin(double(k));
  return w;
}

// The three memory orders of the kernel table: the lattice as generated (row by row, bonds
// in pair-search order), shuffled (particles and bonds in random order, as a deposit leaves
// them), and the Hilbert order that scenes get from dem::kReorderFromParticles particles up.
void set_order(dem::World& w, const std::string& order) {
  if (order == "generated") return;
  if (order == "hilbert") return dem::reorder_world(w, dem::hilbert_order(w.p));
  std::vector<std::int32_t> perm(w.p.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937_64 rng(1);
  std::shuffle(perm.begin(), perm.end(), rng);
  dem::reorder_world(w, perm);
  // reorder_world stores the bonds colour by colour; a deposit's bonds are in search order.
  std::vector<std::int32_t> bperm(w.bonds.size());
  std::iota(bperm.begin(), bperm.end(), 0);
  std::shuffle(bperm.begin(), bperm.end(), rng);
  dem::permute_bonds(w.bonds, bperm);
}

}  // namespace

// ns per bond update (the coloured kernel: the vector one a run uses, and the scalar loop)
// and per bond and particle step (a whole Verlet step), for each size, memory order and
// thread count.
nlohmann::json kernel_table(const std::vector<int>& sizes, int reps) {
  nlohmann::json rows = nlohmann::json::array();
  const int max_threads = threads::max_threads();
  for (int n : sizes) {
    for (const std::string order : {"generated", "shuffled", "hilbert"}) {
      dem::World w = moving_lattice(n);
      set_order(w, order);
      const dem::BondSchedule sched = dem::schedule_bonds(w.bonds, w.p.size());
      for (int threads : {1, 2}) {
        if (threads > max_threads && threads > 1) continue;
        threads::set_max_threads(threads);
        // Small lattices repeat the evaluation, so that each timed sample lasts milliseconds.
        const int inner = int(std::max<std::size_t>(1, 400000 / std::max<std::size_t>(1, w.bonds.size())));
        auto per_update = [&](dem::BondKernel kernel) {
          return median_seconds(reps, [&] {
                   for (int e = 0; e < inner; ++e) dem::add_bond_forces(w.p, w.bonds, sched, kernel);
                 }) / inner;
        };
        const double tb = per_update(dem::BondKernel::kVector), tb_scalar = per_update(dem::BondKernel::kScalar);
        // A step in steady state: the step loop's own clock, without the run's setup
        // (colouring, the first force evaluation, the first ledger sample). The ledger is
        // checked every 64 steps, as in every run.
        dem::RunOptions o;
        o.dt_s = 1e-8;
        o.steps = n >= 1000000 ? 20 : (n >= 100000 ? 50 : 500);
        o.sample_every = o.steps;
        dem::StableStep st;
        st.dt_stable_s = 1.0;
        std::vector<double> loop;
        for (int r = 0; r < reps; ++r) loop.push_back(dem::run(w, o, st).loop_wall_s);
        std::sort(loop.begin(), loop.end());
        const double ts = loop[loop.size() / 2] / double(o.steps);
        rows.push_back({{"particles", w.p.size()}, {"bonds", w.bonds.size()}, {"order", order}, {"threads", threads},
                        {"colours", sched.colours()}, {"blocks", sched.blocks},
                        {"kernel", dem::bond_kernel_target(dem::BondKernel::kVector)},
                        {"ns_per_bond_update", 1e9 * tb / double(w.bonds.size())},
                        {"ns_per_bond_update_scalar", 1e9 * tb_scalar / double(w.bonds.size())},
                        {"ns_per_bond_step", 1e9 * ts / double(w.bonds.size())},
                        {"ns_per_particle_step", 1e9 * ts / double(w.p.size())},
                        {"steps_per_second", 1.0 / ts}});
        const nlohmann::json& row = rows.back();
        std::fprintf(stderr, "  %8zu particles, %-9s order, %d thread(s): %6.2f ns/bond update (scalar %6.2f), %6.2f ns/bond step, %8.1f steps/s\n",
                     w.p.size(), order.c_str(), threads, row["ns_per_bond_update"].get<double>(),
                     row["ns_per_bond_update_scalar"].get<double>(), row["ns_per_bond_step"].get<double>(),
                     row["steps_per_second"].get<double>());
      }
    }
  }
  threads::set_max_threads(max_threads);
  return rows;
}

// The machine's memory bandwidth (a STREAM-style triad a = b + s c over arrays far larger
// than the caches, 24 bytes moved per element): the bound on any kernel that streams.
nlohmann::json memory_bandwidth(int reps) {
  const std::size_t n = std::size_t(1) << 24;  // 3 x 128 MiB
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  nlohmann::json rows = nlohmann::json::array();
  const int max_threads = threads::max_threads();
  for (int threads : {1, 2}) {
    if (threads > max_threads && threads > 1) continue;
    threads::set_max_threads(threads);
    const double t = median_seconds(reps, [&] {
      const std::ptrdiff_t nn = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t k = 0; k < nn; ++k) a[k] = b[k] + 3.0 * c[k];
    });
    const double gbs = 24.0 * double(n) / t / 1e9;
    rows.push_back({{"threads", threads}, {"triad_GB_s", gbs}});
    std::fprintf(stderr, "  memory triad, %d thread(s): %.1f GB/s\n", threads, gbs);
  }
  threads::set_max_threads(max_threads);
  return rows;
}

// The wave test as planned against the same test with every kernel switched on (contacts
// searched, gravity and damping evaluated at zero strength, the crack law checked).
nlohmann::json plan_speedup(const std::string& scene_path, int reps) {
  const dem::Scene sc = dem::load_scene(scene_path);
  dem::World w = dem::build_world(sc);
  const dem::StableStep st = dem::stable_step(w.p, w.bonds);
  dem::RunOptions o = dem::build_run_options(sc, w, st);
  o.region_probe = dem::horizontal_regions(w, 6, 1);
  const double planned = median_seconds(reps, [&] {
    dem::World c = w;
    dem::run(c, o, st);
  });
  dem::World all = w;
  all.contacts = true;
  all.contact.kn_N_m = 1e6;
  all.contact.kt_N_m = 5e5;
  all.contact.skin_m = 0.2e-3;
  all.gravity = true;
  all.gx_m_s2 = 1e-30;
  all.local_damping = 1e-30;
  all.material.K_Ic_Pa_sqrt_m = 1e30;
  dem::RunOptions oa = o;
  oa.evolution = dem::make_crack_growth(dem::CrackLaw{}, nullptr, false);
  const double everything = median_seconds(reps, [&] {
    dem::World c = all;
    dem::run(c, oa, st);
  });
  std::fprintf(stderr, "  wave test: planned %.3f s, every kernel %.3f s, speedup %.2f\n", planned, everything,
               everything / planned);
  return {{"scene", scene_path}, {"planned_s", planned}, {"every_kernel_s", everything},
          {"speedup", everything / planned}};
}

}  // namespace granlab::bench
