#include "lab/griffith_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/plot.h"

namespace granlab::lab {

namespace {

// Disks and bonds of a window of the sample around the crack: the initial crack's severed
// bonds thick blue, new breaks thick red, intact bonds thin light.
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
    segs.push_back(g);
  }
}

}  // namespace

void write_fig6(const std::string& path, const std::vector<CrackSweep>& sweeps, const dem::GriffithSpec& s,
                double intact_Pa) {
  std::vector<plot::Series> series;
  int color = 0;
  for (const CrackSweep& sw : sweeps) {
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

}  // namespace granlab::lab
