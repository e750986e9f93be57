// granlab bench [--json] [--out DIR] [--quick] [--only kernel|plan|tradeoffs|continuum]
// Speed and run time against error. Steps: kernel timings over sizes and threads; the run
// plan's saving on a wave test; the trade-off curves (time step, sample size, loading rate)
// with their Pareto fronts. Every time is the median of repeated runs.
#include "core/threads.h"
#include "core/data_dir.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <random>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "continuum/bench.h"
#include "continuum/material.h"
#include "dem/bond_kernel.h"
#include "dem/crack_growth.h"
#include "dem/griffith.h"
#include "dem/reorder.h"
#include "dem/scene.h"
#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/wave_lab.h"
#include "plot/plot.h"

namespace granlab::app {

namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double median_seconds(int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

dem::World lattice(int n_particles) {
  const int side = int(std::lround(std::sqrt(double(n_particles))));
  dem::World w;
  dem::build_lattice(w, {"square", side, side, 1e-4}, 1e-3, 2650.0);
  dem::bond_pairs_within(w, 1.5e-4);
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

// ns per bond update (the coloured kernel) and per particle step (a whole Verlet step),
// for each size, memory order and thread count.
nlohmann::json kernel_table(const std::vector<int>& sizes, int reps) {
  nlohmann::json rows = nlohmann::json::array();
  const int max_threads = threads::max_threads();
  for (int n : sizes) {
    for (const std::string order : {"generated", "shuffled", "hilbert"}) {
      dem::World w = lattice(n);
      set_order(w, order);
      const dem::BondSchedule sched = dem::colour_bonds(w.bonds, w.p.size());
      for (int threads : {1, 2}) {
        if (threads > max_threads && threads > 1) continue;
        threads::set_max_threads(threads);
        const double tb = median_seconds(reps, [&] { dem::add_bond_forces(w.p, w.bonds, sched); });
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
                        {"colours", sched.colours()},
                        {"ns_per_bond_update", 1e9 * tb / double(w.bonds.size())},
                        {"ns_per_particle_step", 1e9 * ts / double(w.p.size())},
                        {"steps_per_second", 1.0 / ts}});
        std::fprintf(stderr, "  %8zu particles, %-9s order, %d thread(s): %6.2f ns/bond update, %7.2f ns/particle step, %8.1f steps/s\n",
                     w.p.size(), order.c_str(), threads, rows.back()["ns_per_bond_update"].get<double>(),
                     rows.back()["ns_per_particle_step"].get<double>(), rows.back()["steps_per_second"].get<double>());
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

// Indices of the Pareto-optimal points (no other point is both faster and more accurate).
std::vector<std::size_t> pareto(const std::vector<double>& time, const std::vector<double>& error) {
  std::vector<std::size_t> front;
  for (std::size_t a = 0; a < time.size(); ++a) {
    bool dominated = false;
    for (std::size_t b = 0; b < time.size(); ++b)
      if (b != a && time[b] <= time[a] && error[b] <= error[a] && (time[b] < time[a] || error[b] < error[a]))
        dominated = true;
    if (!dominated) front.push_back(a);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) { return time[a] < time[b]; });
  return front;
}

void tradeoff_plot(const std::string& path, const std::string& title, const std::string& what,
                   const std::vector<double>& time, const std::vector<double>& error) {
  plot::Series pts{time, error, "runs", plot::Series::Style::Markers, 0};
  plot::Series front;
  front.label = "Pareto front";
  front.style = plot::Series::Style::Line;
  front.color = 1;
  for (std::size_t k : pareto(time, error)) {
    front.x.push_back(time[k]);
    front.y.push_back(error[k]);
  }
  plot::Axes ax;
  ax.title = title;
  ax.xlabel = "wall time (s)";
  ax.ylabel = what;
  ax.logx = ax.logy = true;
  plot::line_plot(path, ax, {pts, front});
}

nlohmann::json rows_with_front(nlohmann::json rows, const std::vector<double>& t, const std::vector<double>& e) {
  std::vector<std::size_t> f = pareto(t, e);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k]["pareto"] = std::find(f.begin(), f.end(), k) != f.end();
  return rows;
}

// Time step fraction against wave-speed error (lattice, analytic c_P) and energy error.
nlohmann::json dt_tradeoff(const std::string& out, int reps) {
  const std::string scene = data_path("scenes/lattice_wave.toml");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> t, e_speed, e_energy;
  for (double f : {0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.95}) {
    const dem::Scene sc = dem::load_scene(scene, {"time.dt_fraction=" + std::to_string(f), "sample.lattice.columns=60"});
    dem::WaveLabResult r;
    const double secs = median_seconds(reps, [&] { r = dem::run_wave_lab(sc); });
    const dem::Bonds& b = r.world.bonds;
    const double c_p = b.d0[0] * std::sqrt(b.kn[0] / r.world.p.m[0]);
    const double err = std::abs(r.p.speeds.spectrum_m_s / c_p - 1.0);
    // Plain energy swing after the drive: max relative deviation of T + U.
    const auto& L = r.p.run.ledger;
    double ref = 0, dev = 0;
    bool have = false;
    for (std::size_t k = 0; k < L.kinetic.size(); ++k) {
      if (r.p.run.time_s[k] <= 4e-6 + 1e-9) continue;
      const double E = L.kinetic[k] + L.bond[k];
      if (!have) ref = E, have = true;
      dev = std::max(dev, std::abs(E - ref));
    }
    const double eerr = have ? dev / ref : 0.0;
    rows.push_back({{"dt_fraction", f}, {"wall_s", secs}, {"wave_speed_error", err}, {"energy_error", eerr},
                    {"shadow_energy_drift", r.p.shadow_drift}});
    t.push_back(secs);
    e_speed.push_back(std::max(err, 1e-9));
    e_energy.push_back(std::max(eerr, 1e-12));
    std::fprintf(stderr, "  dt %.2f of stable: %.3f s, speed error %.2e, energy swing %.2e\n", f, secs, err, eerr);
  }
  if (!out.empty()) {
    tradeoff_plot(out + "/tradeoff_dt_speed.png", "Time step: wave-speed error against time", "|c/c_analytic - 1|", t,
                  e_speed);
    tradeoff_plot(out + "/tradeoff_dt_energy.png", "Time step: energy swing against time", "energy swing", t, e_energy);
  }
  return rows_with_front(rows, t, e_speed);
}

// Sample width against the boundary effect on the S speed (free sides of a lattice block).
nlohmann::json size_tradeoff(const std::string& out, int reps) {
  const std::string scene = data_path("scenes/lattice_wave.toml");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> t, e;
  for (int cols : {30, 60, 120, 200, 300}) {
    const dem::Scene sc = dem::load_scene(scene, {"sample.lattice.columns=" + std::to_string(cols)});
    dem::WaveLabResult r;
    const double secs = median_seconds(reps, [&] { r = dem::run_wave_lab(sc); });
    const dem::Bonds& b = r.world.bonds;
    const double c_s = r.world.p.r[0] * std::sqrt(2.0 * b.ks[0] / r.world.p.m[0]);
    const double err = std::abs(r.s.speeds.spectrum_m_s / c_s - 1.0);
    rows.push_back({{"columns", cols}, {"rows", 30}, {"particles", r.n_particles}, {"wall_s", secs},
                    {"s_speed_error", err}});
    t.push_back(secs);
    e.push_back(std::max(err, 1e-9));
    std::fprintf(stderr, "  %d x 30 lattice: %.3f s, S-speed boundary error %.2e\n", cols, secs, err);
  }
  if (!out.empty()) tradeoff_plot(out + "/tradeoff_size.png", "Sample width: S-speed boundary effect against time", "|c_s/c_analytic - 1|", t, e);
  return rows_with_front(rows, t, e);
}

// Loading rate of the explicit tensile test against its strength error (the static path
// is the rate-free reference).
nlohmann::json rate_tradeoff(const std::string& out) {
  const dem::GriffithSpec s = dem::paper_spec();
  const dem::CrackLaw law;
  const dem::StrengthResult ref = dem::static_strength(s, dem::CrackSet::Flat, 5, law);
  dem::World w = dem::build_tensile_sample(s);
  const dem::StableStep st = dem::stable_step(w.p, w.bonds);
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> t, e;
  for (double steps : {1250.0, 2500.0, 5000.0, 10000.0, 20000.0}) {
    dem::DynamicOptions o;
    o.pull_m_s = ref.load_m / (steps * o.dt_fraction * st.dt_stable_s);
    o.duration_s = 1.5 * ref.load_m / o.pull_m_s;
    dem::DynamicResult d;
    const double secs = median_seconds(1, [&] { d = dem::dynamic_strength(s, dem::CrackSet::Flat, 5, law, o); });
    const double err = d.strength_Pa > 0 ? std::abs(d.strength_Pa / ref.strength_Pa - 1.0) : 1.0;
    rows.push_back({{"steps_to_static_strength", steps}, {"pull_m_s", o.pull_m_s}, {"wall_s", secs},
                    {"strength_error", err}});
    t.push_back(secs);
    e.push_back(std::max(err, 1e-9));
    std::fprintf(stderr, "  pull over %.0f steps: %.3f s, strength error %.2e\n", steps, secs, err);
  }
  if (!out.empty()) tradeoff_plot(out + "/tradeoff_rate.png", "Loading rate: strength error against time", "|sigma/sigma_static - 1|", t, e);
  return rows_with_front(rows, t, e);
}

// The continuum's explicit kernel (ns per element update) and its mesh trade-off.
nlohmann::json continuum_bench(const std::string& out, bool quick, nlohmann::json& tradeoff) {
  nlohmann::json rows = nlohmann::json::array();
  const std::vector<int> sides = quick ? std::vector<int>{16, 64} : std::vector<int>{16, 64, 256};
  for (int side : sides)
    for (int threads : {1, 2}) {
      const double ns = continuum::ns_per_element_update(side, side, quick ? 3 : 20, threads);
      rows.push_back({{"elements", 4 * side * side}, {"threads", threads}, {"ns_per_element_update", ns}});
      std::fprintf(stderr, "  continuum %7d elements, %d thread(s): %6.2f ns/element update\n", 4 * side * side,
                   threads, ns);
    }
  const continuum::PlaneElasticity mat = continuum::isotropic(3.0e9, 0.27, 1670.0, continuum::Plane::kStrain);
  std::vector<double> t, e;
  tradeoff = nlohmann::json::array();
  for (const auto& m : continuum::mesh_tradeoff(mat, {4, 10, 20, 40, 80})) {
    tradeoff.push_back({{"elements_per_wavelength", m.elements_per_wavelength}, {"wave_speed_error", m.error},
                        {"wall_s", m.seconds}});
    t.push_back(std::max(m.seconds, 1e-6));
    e.push_back(std::max(std::abs(m.error), 1e-9));
    std::fprintf(stderr, "  continuum %d elements per wavelength: error %.2e, %.4f s\n", m.elements_per_wavelength,
                 m.error, m.seconds);
  }
  if (!out.empty())
    tradeoff_plot(out + "/tradeoff_mesh.png", "Continuum mesh: P-speed error against time", "|c/c_l - 1|", t, e);
  tradeoff = rows_with_front(tradeoff, t, e);
  return rows;
}

struct BenchArgs {
  bool json = false, quick = false;
  std::string out, only;
};

void run_bench(const BenchArgs& a) {
  if (!a.out.empty()) std::filesystem::create_directories(a.out);
  const int reps = a.quick ? 1 : 5;
  auto want = [&](const char* part) { return a.only.empty() || a.only == part; };
  nlohmann::json j;
  if (want("kernel")) {
    std::cerr << "bench: kernels (median of " << reps << ")\n";
    j["kernel"] = kernel_table(a.quick ? std::vector<int>{1000, 10000} : std::vector<int>{1000, 10000, 100000, 1000000}, reps);
    j["memory_bandwidth"] = memory_bandwidth(reps);
  }
  if (want("plan")) {
    std::cerr << "bench: run plan\n";
    j["plan_speedup"] = plan_speedup(data_path("scenes/paper_wave.toml"), reps);
  }
  if (want("tradeoffs")) {
    std::cerr << "bench: time step against error\n";
    j["tradeoffs"]["dt_fraction"] = dt_tradeoff(a.out, a.quick ? 1 : 3);
    std::cerr << "bench: sample size against boundary effect\n";
    j["tradeoffs"]["sample_size"] = size_tradeoff(a.out, 1);
    std::cerr << "bench: loading rate against strength error\n";
    j["tradeoffs"]["loading_rate"] = rate_tradeoff(a.out);
  }
  if (want("continuum")) {
    std::cerr << "bench: continuum kernel and mesh\n";
    nlohmann::json mesh;
    j["continuum_kernel"] = continuum_bench(a.out, a.quick, mesh);
    j["tradeoffs"]["continuum_mesh"] = mesh;
  }
  j["threads_available"] = threads::max_threads();
  if (a.json) std::cout << j.dump(2) << "\n";
  else std::cerr << j.dump(2) << "\n";
}

}  // namespace

void register_bench(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Speed, and run time against error");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->add_option("--out", a->out, "directory for the trade-off plots (PNG)");
  cmd->add_flag("--quick", a->quick, "small sizes and single repetitions (a smoke run)");
  cmd->add_option("--only", a->only, "one part: kernel, plan, tradeoffs or continuum")
      ->check(CLI::IsMember({"kernel", "plan", "tradeoffs", "continuum"}));
  cmd->callback([a] { run_bench(*a); });
}

}  // namespace granlab::app
