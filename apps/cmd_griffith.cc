// granlab griffith [--geometry paper|large] [--set flat|irregular|connected|all]
//                  [--cracks A:B,N,...] [--large-scale K] [--out DIR] [--plot F.png] [--json]
// Strength against initial crack length (physics.md section 6.2). Steps: parse, build the
// geometry, sweep the crack sets (static event-driven path by default), fit, write, report.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "lab/crack_list.h"
#include "core/errors.h"
#include "dem/griffith.h"
#include "dem/stable_step.h"
#include "plot/plot.h"

namespace granlab::app {

namespace {

struct GriffithArgs {
  std::string geometry = "paper", set = "all", cracks = "1:25", out, plot, method = "static", law = "stress_intensity";
  int large_scale = 2;
  double gap_m = 1e-4, m_II = 0, steps_to_break = 20000;
  bool json = false, peak = false;
};

struct SweepPoint {
  int n = 0;
  double a_m = 0;
  dem::StrengthResult r;
};

struct Sweep {
  dem::CrackSet set;
  std::vector<SweepPoint> points;
};

dem::GriffithSpec make_spec(const GriffithArgs& a) {
  dem::GriffithSpec s;
  if (a.geometry == "paper") s = dem::paper_spec();
  else if (a.geometry == "large") s = dem::large_spec(a.large_scale);
  else throw InputError("--geometry '" + a.geometry + "': allowed are paper, large");
  if (!(a.gap_m > 0 && a.gap_m < s.radius_m)) throw InputError("--gap: need 0 < gap < R = 1 mm");
  s.gap_m = a.gap_m;
  return s;
}

dem::CrackLaw make_law(const GriffithArgs& a) {
  dem::CrackLaw law;
  law.kind = dem::parse_crack_law(a.law);
  if (!(a.m_II >= 0)) throw InputError("--mII: need >= 0");
  law.m_II = a.m_II;
  return law;
}

// One strength: the static event loop, or the explicit run at a rate that reaches the static
// first-break load after about `steps_to_break` steps.
dem::StrengthResult strength(const GriffithArgs& a, const dem::GriffithSpec& s, dem::CrackSet set, int n,
                             const dem::CrackLaw& law) {
  dem::StaticOptions opt;
  if (a.peak) {
    // Past the first break to failure (the reaction falling below a fraction of its peak).
    opt.stop_at_first_break = false;
    opt.max_events = 20000;
  }
  dem::StrengthResult st = dem::static_strength(s, set, n, law, opt);
  if (a.method == "static") return st;
  dem::World w = dem::build_tensile_sample(s);
  const double dt = 0.5 * dem::stable_step(w.p, w.bonds).dt_stable_s;
  dem::DynamicOptions o;
  o.pull_m_s = st.load_m / (a.steps_to_break * dt);
  o.duration_s = 1.5 * st.load_m / o.pull_m_s;
  const dem::DynamicResult d = dem::dynamic_strength(s, set, n, law, o);
  dem::StrengthResult r;
  r.strength_Pa = d.strength_Pa;
  r.load_m = d.load_m;
  if (!d.log.breaks.empty()) {
    r.first_bond = d.log.breaks[0].bond;
    r.first_x_m = d.log.breaks[0].x_m;
    r.first_y_m = d.log.breaks[0].y_m;
  }
  return r;
}

std::vector<Sweep> run_sweeps(const GriffithArgs& a, const dem::GriffithSpec& s, const dem::CrackLaw& law,
                              const std::vector<int>& lengths) {
  std::vector<dem::CrackSet> sets;
  if (a.set == "all") sets = {dem::CrackSet::Flat, dem::CrackSet::Irregular, dem::CrackSet::Connected};
  else sets = {dem::parse_crack_set(a.set)};
  std::vector<Sweep> out;
  for (dem::CrackSet set : sets) {
    Sweep sw{set, {}};
    for (int n : lengths) {
      sw.points.push_back({n, dem::half_length_m(s, n), strength(a, s, set, n, law)});
      std::fprintf(stderr, "  %-9s N = %3d  a = %.3f mm  strength %.4g Pa\n", dem::to_string(set), n,
                   sw.points.back().a_m * 1e3, sw.points.back().r.strength_Pa);
    }
    out.push_back(std::move(sw));
  }
  return out;
}

nlohmann::json fits_json(const std::vector<Sweep>& sweeps, const dem::GriffithSpec& s) {
  nlohmann::json f = nlohmann::json::object();
  for (const Sweep& sw : sweeps) {
    std::vector<double> a, sig;
    for (const auto& p : sw.points) a.push_back(p.a_m), sig.push_back(p.r.strength_Pa);
    const dem::LogLogFit ll = dem::loglog_fit(a, sig, dem::half_length_m(s, 6));
    const dem::OffsetPowerFit op = dem::offset_power_fit(a, sig, dem::half_length_m(s, 4));
    nlohmann::json j;
    j["loglog_slope_N_ge_6"] = {{"slope", ll.slope}, {"intercept_log_Pa", ll.intercept}, {"points", ll.points}};
    if (op.points >= 3)
      j["offset_power_N_ge_4"] = {{"m", op.m}, {"A", op.A}, {"a0_m", op.a0_m}, {"rms_log", op.rms_log},
                                  {"points", op.points}, {"a0_at_bound", op.a0_at_bound},
                                  {"model", "sigma = A (a + a0)^-m"}};
    f[dem::to_string(sw.set)] = j;
  }
  return f;
}

// fig6.png: log-log strength against half-length, the three sets, a slope -1/2 reference
// through the flat set's longest crack.
void write_fig6(const std::string& path, const std::vector<Sweep>& sweeps, const dem::GriffithSpec& s,
                double intact_Pa) {
  std::vector<plot::Series> series;
  int color = 0;
  for (const Sweep& sw : sweeps) {
    plot::Series ser;
    for (const auto& p : sw.points) ser.x.push_back(p.a_m * 1e3), ser.y.push_back(p.r.strength_Pa / 1e6);
    ser.label = std::string("set ") + dem::to_string(sw.set);
    ser.style = plot::Series::Style::LineMarkers;
    ser.color = color++;
    series.push_back(ser);
  }
  const auto& ref = sweeps.front().points;
  if (!ref.empty()) {
    const double a1 = ref.back().a_m * 1e3, s1 = ref.back().r.strength_Pa / 1e6;
    plot::Series g;
    for (double a : {ref.front().a_m * 1e3, a1}) g.x.push_back(a), g.y.push_back(s1 * std::sqrt(a1 / a));
    g.label = "slope -1/2";
    g.style = plot::Series::Style::Dashed;
    g.color = 7;
    series.push_back(g);
  }
  plot::Axes ax;
  char title[200];
  std::snprintf(title, sizeof title, "Griffith test, %s geometry %d x %d (intact %.3g MPa)", s.name.c_str(), s.rows,
                s.columns, intact_Pa / 1e6);
  ax.title = title;
  ax.xlabel = "crack half-length a = N s / 2 (mm)";
  ax.ylabel = "strength (MPa)";
  ax.logx = ax.logy = true;
  plot::line_plot(path, ax, series);
}

// Disks and bonds of a window of the sample around the crack; severed bonds grey, broken
// ones red, intact bonds thin light.
void add_window(const dem::World& w, const dem::GriffithSpec& s, const std::vector<char>& initial, int rows_half,
                int cols_half, double dy, std::vector<plot::Disk>& disks, std::vector<plot::Segment>& segs) {
  const int r0 = s.rows / 2 - 1, cmid = s.columns / 2;
  auto inside = [&](int k) {
    const int r = k / s.columns, c = k % s.columns;
    return std::abs(r - r0) <= rows_half && std::abs(c - cmid) <= cols_half;
  };
  for (std::size_t k = 0; k < w.p.size(); ++k)
    if (inside(int(k))) disks.push_back({w.p.x[k], w.p.y[k] + dy, w.p.r[k], 7, false});
  for (std::size_t k = 0; k < w.bonds.size(); ++k) {
    const int i = w.bonds.i[k], j = w.bonds.j[k];
    if (!inside(i) || !inside(j)) continue;
    plot::Segment g{w.p.x[i], w.p.y[i] + dy, w.p.x[j], w.p.y[j] + dy, 7, 0.5};
    if (initial[k]) g.color = 0, g.width_px = 3;
    else if (w.bonds.broken[k]) g.color = 3, g.width_px = 3;
    plot::Segment* seg = &g;
    segs.push_back(*seg);
  }
}

void write_failure(const std::string& path, const dem::GriffithSpec& s, dem::CrackSet set, int n,
                   const dem::CrackLaw& law) {
  dem::World w0 = dem::build_tensile_sample(s);
  const auto bonds = dem::crack_bonds(w0, s, set, n);
  std::vector<char> initial(w0.bonds.size(), 0);
  for (auto k : bonds) initial[k] = 1;
  dem::StaticOptions opt;
  opt.stop_at_first_break = false;
  opt.max_events = s.rows * s.columns > 2000 ? 150 : 2000;
  dem::World w;
  const dem::StrengthResult r = dem::static_strength(s, set, n, law, opt, &w);
  std::vector<plot::Disk> disks;
  std::vector<plot::Segment> segs;
  add_window(w, s, initial, std::min(s.rows, 12), std::min(s.columns / 2, n + 12), 0, disks, segs);
  char title[200];
  std::snprintf(title, sizeof title, "%s crack N = %d: initial (blue) and new breaks (red); peak %.3g MPa", dem::to_string(set),
                n, r.peak_Pa / 1e6);
  plot::scene_plot(path, title, disks, segs);
}

void write_crack_sets(const std::string& path, const dem::GriffithSpec& s, int n) {
  std::vector<plot::Disk> disks;
  std::vector<plot::Segment> segs;
  double dy = 0;
  for (dem::CrackSet set : {dem::CrackSet::Connected, dem::CrackSet::Irregular, dem::CrackSet::Flat}) {
    dem::World w = dem::build_tensile_sample(s);
    std::vector<char> initial(w.bonds.size(), 0);
    for (auto k : dem::crack_bonds(w, s, set, n)) initial[k] = 1;
    add_window(w, s, initial, 2, n / 2 + 4, dy, disks, segs);
    dy += 7 * dem::spacing_m(s);
  }
  plot::scene_plot(path, "crack sets, N = " + std::to_string(n) + " (bottom: connected, middle: irregular, top: flat)",
                   disks, segs);
}

void run_griffith(const GriffithArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const dem::GriffithSpec s = make_spec(a);
  const dem::CrackLaw law = make_law(a);
  if (a.method != "static" && a.method != "dynamic") throw InputError("--method '" + a.method + "': allowed are static, dynamic");
  const std::vector<int> lengths = lab::parse_crack_list("--cracks", a.cracks, s.columns - 2);
  std::fprintf(stderr, "griffith: %s geometry, %d rows x %d columns, gap %.3g m, %s path\n", s.name.c_str(), s.rows,
               s.columns, s.gap_m, a.method.c_str());
  const dem::StrengthResult intact_r = strength(a, s, dem::CrackSet::Flat, 0, law);
  const double intact = intact_r.strength_Pa;
  std::fprintf(stderr, "  intact strength %.4g Pa\n", intact);
  const std::vector<Sweep> sweeps = run_sweeps(a, s, law, lengths);
  const double sweep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j;
  j["geometry"] = s.name;
  j["rows"] = s.rows;
  j["columns"] = s.columns;
  j["gap_m"] = s.gap_m;
  j["spacing_m"] = dem::spacing_m(s);
  j["width_m"] = dem::width_m(s);
  j["method"] = a.method;
  j["law"] = a.law;
  j["half_length_convention"] = "a = N s / 2, s = 2R + gap (horizontal projection, all sets)";
  j["stress_convention"] = "reaction on the top row / (columns * s), per unit thickness";
  j["intact_strength_Pa"] = intact;
  if (a.peak && a.method == "static") j["intact_peak_Pa"] = intact_r.peak_Pa;
  j["sets"] = nlohmann::json::object();
  for (const Sweep& sw : sweeps) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& p : sw.points) {
      arr.push_back({{"n_bonds", p.n}, {"half_length_m", p.a_m}, {"strength_Pa", p.r.strength_Pa},
                     {"first_break_x_m", p.r.first_x_m}, {"first_break_y_m", p.r.first_y_m}});
      if (a.peak && a.method == "static") arr.back()["peak_Pa"] = p.r.peak_Pa;
    }
    j["sets"][dem::to_string(sw.set)] = arr;
  }
  j["fits"] = fits_json(sweeps, s);
  j["sweep_wall_s"] = sweep_s;

  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    write_fig6(a.out + "/fig6.png", sweeps, s, intact);
    write_crack_sets(a.out + "/crack_sets.png", dem::paper_spec(), std::min(12, lengths.back()));
    write_failure(a.out + "/failure.png", s, sweeps.front().set, lengths.back(), law);
    std::fprintf(stderr, "figures in %s (fig6.png, crack_sets.png, failure.png)\n", a.out.c_str());
  }
  std::fprintf(stderr, "sweep wall time %.2f s\n", sweep_s);
  if (!a.plot.empty()) {
    write_fig6(a.plot, sweeps, s, intact);
    std::fprintf(stderr, "strength plot in %s\n", a.plot.c_str());
  }
  if (a.json) std::cout << j.dump(2) << "\n";
  else std::cerr << j["fits"].dump(2) << "\n";
}

}  // namespace

void register_griffith(CLI::App& app) {
  auto a = std::make_shared<GriffithArgs>();
  auto* cmd = app.add_subcommand("griffith", "strength against initial crack length (the paper's Fig. 6)");
  cmd->add_option("--geometry", a->geometry, "paper (8 x 59) or large (boundaries do not matter)")->default_val("paper");
  cmd->add_option("--set", a->set, "flat, irregular, connected or all")->default_val("all");
  cmd->add_option("--cracks", a->cracks, "crack lengths in bonds: a comma list of N or A:B, e.g. 1:25,50,100")->default_val("1:25");
  cmd->add_option("--out", a->out, "directory for fig6.png, crack_sets.png, failure.png");
  cmd->add_option("--plot", a->plot, "write only the log-log strength plot (Fig. 6) to this PNG file");
  cmd->add_flag("--json", a->json, "print one JSON object on stdout");
  cmd->add_flag("--peak", a->peak, "static path: load each sample past its first break to failure and report the peak stress");
  cmd->add_option("--method", a->method, "static (event-driven, default) or dynamic (explicit run)")->default_val("static");
  cmd->add_option("--law", a->law, "stress_intensity or energy_release")->default_val("stress_intensity");
  cmd->add_option("--mII", a->m_II, "mode-II weight of the stress-intensity law")->default_val(0.0);
  cmd->add_option("--gap", a->gap_m, "lattice surface gap (m)")->default_val(1e-4);
  cmd->add_option("--large-scale", a->large_scale, "size of the large geometry: 50+50k rows x 101+100k columns "
                 "(k = 8: 405k particles, minutes and GiB per solve)")
      ->default_val(2)->check(CLI::Range(1, 8));
  cmd->add_option("--steps-to-break", a->steps_to_break, "dynamic path: steps to reach the static strength")
      ->default_val(20000.0);
  cmd->callback([a] { run_griffith(*a); });
}

}  // namespace granlab::app
