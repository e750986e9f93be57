// ns per bond update and per particle step of the DEM core on square lattices from 1e3 to
// 1e6 particles. Run: build/bench/bench_dem --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "bench/lattice.h"
#include "dem/bond_kernel.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"

using namespace granlab::dem;

namespace {

// The benchmarks' lattice with a random velocity field.
World lattice(int n_particles) {
  World w = granlab::bench::square_lattice(n_particles);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> nd;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    w.p.vx[k] = 1e-3 * nd(rng);
    w.p.vy[k] = 1e-3 * nd(rng);
  }
  return w;
}

// The bond kernel alone: one force evaluation over every bond.
void BM_BondKernel(benchmark::State& state) {
  World w = lattice(int(state.range(0)));
  const BondSchedule schedule = colour_bonds(w.bonds, w.p.size());
  for (auto _ : state) {
    std::fill(w.p.fx.begin(), w.p.fx.end(), 0.0);
    std::fill(w.p.fy.begin(), w.p.fy.end(), 0.0);
    std::fill(w.p.t.begin(), w.p.t.end(), 0.0);
    add_bond_forces(w.p, w.bonds, schedule);
    benchmark::ClobberMemory();
  }
  state.counters["bonds"] = double(w.bonds.size());
  state.counters["ns_per_bond_update"] =
      benchmark::Counter(double(w.bonds.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// A whole velocity-Verlet step (forces, kicks, drift, ledger) of an undamped lattice.
void BM_Step(benchmark::State& state) {
  World w = lattice(int(state.range(0)));
  StableStep st;
  st.dt_stable_s = 2e-7;
  RunOptions o;
  o.dt_s = 1e-7;
  o.steps = 20;
  o.sample_every = 1000;
  o.energy_check_every = 1000;
  for (auto _ : state) benchmark::DoNotOptimize(run(w, o, st).steps_done);
  state.counters["particles"] = double(w.p.size());
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      double(w.p.size()) * double(o.steps), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_BondKernel)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
