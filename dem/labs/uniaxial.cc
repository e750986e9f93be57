#include "dem/labs/uniaxial.h"

#include <algorithm>
#include <cmath>

#include "dem/static/static_network.h"

namespace granlab::dem {

namespace {

double mean_y(const Particles& p, const std::vector<std::int32_t>& g) {
  double s = 0;
  for (auto k : g) s += p.y[k];
  return g.empty() ? 0.0 : s / double(g.size());
}

}  // namespace

UniaxialResult uniaxial_stiffness(const World& w, const std::vector<std::int32_t>& bottom,
                                  const std::vector<std::int32_t>& top, double width_m) {
  UniaxialResult r;
  r.n_bottom = bottom.size();
  r.n_top = top.size();
  r.width_m = width_m;
  r.grip_height_m = mean_y(w.p, top) - mean_y(w.p, bottom);
  StaticLoading load;
  load.fixed = bottom;
  load.driven = top;
  load.ux_m = 0;
  load.uy_m = 1;
  const LinearSolution s = solve_linear(w.p, w.bonds, load);
  r.ok = s.ok && r.grip_height_m > 0 && width_m > 0;
  r.reaction_N_m = s.reaction_y_N_m;
  if (r.ok) r.stiffness_Pa = s.reaction_y_N_m * r.grip_height_m / width_m;
  if (r.ok) {
    // The gauge: bands of particles within one radius of y_b + H/4 and y_b + 3H/4.
    const double yb = mean_y(w.p, bottom), y1 = yb + 0.25 * r.grip_height_m, y2 = yb + 0.75 * r.grip_height_m;
    double u1 = 0, u2 = 0, h1 = 0, h2 = 0;
    int n1 = 0, n2 = 0;
    for (std::size_t k = 0; k < w.p.size(); ++k) {
      const double uy = s.u[3 * k + 1];
      if (std::abs(w.p.y[k] - y1) < w.p.r[k]) u1 += uy, h1 += w.p.y[k], ++n1;
      if (std::abs(w.p.y[k] - y2) < w.p.r[k]) u2 += uy, h2 += w.p.y[k], ++n2;
    }
    if (n1 > 0 && n2 > 0) {
      r.gauge_length_m = h2 / n2 - h1 / n1;  // between the bands' mean heights
      if (r.gauge_length_m > 0 && u2 / n2 != u1 / n1)
        r.gauge_stiffness_Pa = (s.reaction_y_N_m / width_m) / ((u2 / n2 - u1 / n1) / r.gauge_length_m);
    }
  }
  return r;
}

std::vector<std::int32_t> top_layer(const Particles& p, double x0_m, double width_m, int bins,
                                    const std::vector<std::int32_t>& exclude) {
  std::vector<std::int32_t> best(bins, -1);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (std::find(exclude.begin(), exclude.end(), std::int32_t(k)) != exclude.end()) continue;
    const int b = int(std::floor((p.x[k] - x0_m) / width_m * bins));
    if (b < 0 || b >= bins) continue;
    if (best[b] < 0 || p.y[k] > p.y[best[b]]) best[b] = std::int32_t(k);
  }
  std::vector<std::int32_t> out;
  for (auto k : best)
    if (k >= 0) out.push_back(k);
  return out;
}

Grips along_grips(const World& w, double width_m) {
  Grips g;
  g.bottom = w.groups.at(w.drives.front().group).members;
  double x0 = HUGE_VAL;
  for (std::size_t k = 0; k < w.p.size(); ++k) x0 = std::min(x0, w.p.x[k] - w.p.r[k]);
  g.top = top_layer(w.p, x0, width_m, int(g.bottom.size()), g.bottom);
  return g;
}

Grips across_grips(const World& turned) {
  Grips g;
  g.bottom = turned.groups.at(turned.drives.front().group).members;
  const double rw = turned.box_width_m;
  g.top = top_layer(turned.p, 0.0, rw, int(std::lround(rw / (2.0 * turned.p.r[0]))), g.bottom);
  return g;
}

}  // namespace granlab::dem
