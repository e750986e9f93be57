#include "dem/porosity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gsl/gsl_integration.h>

namespace granlab::dem {

namespace {

struct Chord {
  double xc, yc, r, y0, y1;
};

// The length of the disk's vertical chord at x inside [y0, y1].
double clipped_chord(double x, void* params) {
  const Chord& c = *static_cast<const Chord*>(params);
  const double d = x - c.xc;
  const double h = std::sqrt(std::max(0.0, c.r * c.r - d * d));
  return std::max(0.0, std::min(c.yc + h, c.y1) - std::max(c.yc - h, c.y0));
}

}  // namespace

double disk_area_in_window(double xc, double yc, double r, const Window& w) {
  const double a = std::max(w.x0, xc - r), b = std::min(w.x1, xc + r);
  if (b <= a || yc - r >= w.y1 || yc + r <= w.y0) return 0.0;
  if (xc - r >= w.x0 && xc + r <= w.x1 && yc - r >= w.y0 && yc + r <= w.y1) return M_PI * r * r;  // inside
  Chord c{xc, yc, r, w.y0, w.y1};
  gsl_function f{&clipped_chord, &c};
  gsl_integration_cquad_workspace* ws = gsl_integration_cquad_workspace_alloc(200);
  double area = 0.0, err = 0.0;
  std::size_t evals = 0;
  gsl_integration_cquad(&f, a, b, 0.0, 1e-10, ws, &area, &err, &evals);
  gsl_integration_cquad_workspace_free(ws);
  return area;
}

double window_porosity(const Particles& p, const Window& w) {
  const double A = (w.x1 - w.x0) * (w.y1 - w.y0);
  if (!(w.x1 > w.x0 && w.y1 > w.y0))
    throw std::invalid_argument("window_porosity: empty window [" + std::to_string(w.x0) + ", " + std::to_string(w.x1) +
                                "] x [" + std::to_string(w.y0) + ", " + std::to_string(w.y1) + "]");
  double solid = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) solid += disk_area_in_window(p.x[k], p.y[k], p.r[k], w);
  return 1.0 - solid / A;
}

Window bulk_window(const Particles& p, double width_m) {
  double top = 0.0, rmax = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.y[k] + p.r[k]), rmax = std::max(rmax, p.r[k]);
  const double d = 2.0 * rmax;
  return {d, width_m - d, d, top - 2.0 * d};
}

double bulk_porosity(const Particles& p, double width_m) { return window_porosity(p, bulk_window(p, width_m)); }

std::vector<double> porosity_profile(const Particles& p, double width_m, double slab_m) {
  double top = 0.0, rmax = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.y[k] + p.r[k]), rmax = std::max(rmax, p.r[k]);
  std::vector<double> out;
  for (double y = 0.0; y < top - 1e-12 * slab_m; y += slab_m)
    out.push_back(window_porosity(p, {2.0 * rmax, width_m - 2.0 * rmax, y, std::min(top, y + slab_m)}));
  return out;
}

}  // namespace granlab::dem
