#include "network/power_cells.h"

#include <algorithm>
#include <cmath>

namespace granlab::network {

namespace {

// Particle centres bucketed on a square grid of spacing h over their bounding box.
struct Grid {
  double x0 = 0, y0 = 0, h = 1;
  int nx = 1, ny = 1;
  std::vector<std::vector<std::int32_t>> bucket;  // row-major, nx * ny
  int col(double x) const { return std::clamp(int(std::floor((x - x0) / h)), 0, nx - 1); }
  int row(double y) const { return std::clamp(int(std::floor((y - y0) / h)), 0, ny - 1); }
  const std::vector<std::int32_t>& at(int c, int r) const { return bucket[std::size_t(r) * nx + c]; }
};

Grid make_grid(const dem::Particles& p, const std::vector<std::uint8_t>& member, double h) {
  Grid g;
  g.h = h;
  double x1 = -INFINITY, y1 = -INFINITY;
  g.x0 = g.y0 = INFINITY;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (!member[q]) continue;
    g.x0 = std::min(g.x0, p.x[q]), x1 = std::max(x1, p.x[q]);
    g.y0 = std::min(g.y0, p.y[q]), y1 = std::max(y1, p.y[q]);
  }
  if (!(x1 >= g.x0)) return g;  // no member: one empty bucket
  g.nx = int(std::floor((x1 - g.x0) / h)) + 1;
  g.ny = int(std::floor((y1 - g.y0) / h)) + 1;
  g.bucket.assign(std::size_t(g.nx) * g.ny, {});
  for (std::size_t q = 0; q < p.size(); ++q)
    if (member[q]) g.bucket[std::size_t(g.row(p.y[q])) * g.nx + g.col(p.x[q])].push_back(std::int32_t(q));
  return g;
}

double largest_radius(const dem::Particles& p) {
  double r = 0;
  for (double v : p.r) r = std::max(r, v);
  return r;
}

// Keeps the part of the convex polygon (coordinates relative to the cell's particle) where
// nx qx + ny qy <= c (Sutherland-Hodgman against one line). A vertex within tol of the line
// counts as inside and makes no intersection: the lattices' cell corners, where three or four
// power planes meet, then stay single vertices.
void clip(Polygon& poly, double nx, double ny, double c, double tol) {
  const std::size_t n = poly.x.size();
  Polygon out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double fp = nx * poly.x[k] + ny * poly.y[k] - c, fq = nx * poly.x[l] + ny * poly.y[l] - c;
    if (fp <= tol) out.x.push_back(poly.x[k]), out.y.push_back(poly.y[k]);
    if ((fp < -tol && fq > tol) || (fp > tol && fq < -tol)) {
      const double t = fp / (fp - fq);
      out.x.push_back(poly.x[k] + t * (poly.x[l] - poly.x[k]));
      out.y.push_back(poly.y[k] + t * (poly.y[l] - poly.y[k]));
    }
  }
  if (out.x.size() < 3) out = Polygon{};
  poly = std::move(out);
}

double farthest_vertex(const Polygon& poly) {
  double r2 = 0;
  for (std::size_t k = 0; k < poly.x.size(); ++k) r2 = std::max(r2, poly.x[k] * poly.x[k] + poly.y[k] * poly.y[k]);
  return std::sqrt(r2);
}

// Particle i's power cell, relative to x_i: the box cut by the power plane of every other
// particle j, taken ring by ring of grid buckets around i's own bucket,
//
//     2 q.e <= |e|^2 + r_i^2 - r_j^2,   e = x_j - x_i.
//
// Stopping radius: after ring m every particle not yet taken is farther than d = m h from x_i
// (x_i lies in its own bucket), and its plane lies at t = (|e|^2 + r_i^2 - r_j^2) / (2 |e|)
// >= (d^2 - D) / (2 d), D = r_max^2 - r_i^2, along e: increasing in |e|. The plane cuts the
// cell only where q.e/|e| > t, and no vertex is farther than rho from x_i; so once
// (d^2 - D) / (2 d) >= rho no later particle can change the cell.
Polygon power_cell(const dem::Particles& p, std::size_t i, const dem::Window& box, const Grid& g, double rmax) {
  const double xi = p.x[i], yi = p.y[i];
  Polygon poly;
  poly.x = {box.x0 - xi, box.x1 - xi, box.x1 - xi, box.x0 - xi};
  poly.y = {box.y0 - yi, box.y0 - yi, box.y1 - yi, box.y1 - yi};
  const double D = rmax * rmax - p.r[i] * p.r[i];
  const int ci = g.col(xi), ri = g.row(yi);
  const int last = std::max(std::max(ci, g.nx - 1 - ci), std::max(ri, g.ny - 1 - ri));
  double rho = farthest_vertex(poly);
  for (int m = 0; m <= last && !poly.x.empty(); ++m) {
    for (int r = std::max(0, ri - m); r <= std::min(g.ny - 1, ri + m); ++r)
      for (int c = std::max(0, ci - m); c <= std::min(g.nx - 1, ci + m); ++c) {
        if (std::max(std::abs(r - ri), std::abs(c - ci)) != m) continue;  // only the ring
        for (std::int32_t j : g.at(c, r)) {
          const double ex = p.x[std::size_t(j)] - xi, ey = p.y[std::size_t(j)] - yi, e2 = ex * ex + ey * ey;
          if (std::size_t(j) == i || e2 == 0.0) continue;  // coincident centres: no plane
          const double rhs = 0.5 * (e2 + p.r[i] * p.r[i] - p.r[std::size_t(j)] * p.r[std::size_t(j)]);
          clip(poly, ex, ey, rhs, 1e-12 * std::sqrt(e2) * rho);
          if (poly.x.empty()) return poly;
        }
      }
    rho = farthest_vertex(poly);
    const double d = m * g.h;
    if (d > 0 && (d * d - D) / (2 * d) >= rho) break;
  }
  return poly;
}

bool touches_box(const Polygon& poly, const dem::Window& box) {
  // Vertices on a box edge come out of the clipping with that coordinate exact (an edge of the
  // box is cut along itself); the tolerance only covers a box edge that was never cut.
  const double tol = 1e-12 * std::max(box.x1 - box.x0, box.y1 - box.y0);
  for (std::size_t k = 0; k < poly.x.size(); ++k)
    if (std::abs(poly.x[k] - box.x0) <= tol || std::abs(poly.x[k] - box.x1) <= tol ||
        std::abs(poly.y[k] - box.y0) <= tol || std::abs(poly.y[k] - box.y1) <= tol)
      return true;
  return false;
}

}  // namespace

double polygon_area(const Polygon& poly) {
  const std::size_t n = poly.x.size();
  if (n < 3) return 0.0;
  // Shoelace, relative to the first vertex (the cells are small beside their coordinates).
  double a = 0;
  for (std::size_t k = 1; k + 1 < n; ++k)
    a += (poly.x[k] - poly.x[0]) * (poly.y[k + 1] - poly.y[0]) - (poly.x[k + 1] - poly.x[0]) * (poly.y[k] - poly.y[0]);
  return 0.5 * a;
}

double segment_fraction_in_polygon(double ax, double ay, double bx, double by, const Polygon& poly) {
  const std::size_t n = poly.x.size();
  if (n < 3) return 0.0;
  const double dx = bx - ax, dy = by - ay;
  double scale = 0;
  for (std::size_t k = 0; k < n; ++k) scale = std::max(scale, std::hypot(poly.x[k] - poly.x[0], poly.y[k] - poly.y[0]));
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const double ex = poly.x[l] - poly.x[k], ey = poly.y[l] - poly.y[k];
    if (std::hypot(ex, ey) <= 1e-12 * scale) continue;  // a vertex left twice by the clipping
    // Inside is the left of each counter-clockwise edge: num + t den >= 0.
    const double num = ex * (ay - poly.y[k]) - ey * (ax - poly.x[k]);
    const double den = ex * dy - ey * dx;
    if (den == 0.0) {
      if (num < 0.0) return 0.0;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t1 > t0 ? t1 - t0 : 0.0;
}

PowerCells power_cells(const dem::Particles& p, const std::vector<std::uint8_t>& wanted, const dem::Window& box) {
  const std::size_t n = p.size();
  PowerCells out;
  out.cell.assign(n, {});
  out.area_m2.assign(n, 0.0);
  out.on_box.assign(n, 0);
  const double rmax = largest_radius(p);
  // Buckets about one disk across: the first ring holds the touching neighbours.
  const double h = rmax > 0 ? 2.0 * rmax : std::max(box.x1 - box.x0, box.y1 - box.y0);
  const Grid g = make_grid(p, std::vector<std::uint8_t>(n, 1), h);
  for (std::size_t i = 0; i < n; ++i) {
    if (!wanted[i]) continue;
    Polygon c = power_cell(p, i, box, g, rmax);
    out.area_m2[i] = polygon_area(c);
    for (std::size_t k = 0; k < c.x.size(); ++k) c.x[k] += p.x[i], c.y[k] += p.y[i];
    const bool outside = p.x[i] < box.x0 || p.x[i] > box.x1 || p.y[i] < box.y0 || p.y[i] > box.y1;
    out.on_box[i] = outside || touches_box(c, box);
    out.cell[i] = std::move(c);
  }
  return out;
}

std::vector<double> bond_fractions_in_cells(const dem::Particles& p, const dem::Bonds& b, const PowerCells& cells) {
  const std::size_t n = p.size();
  std::vector<std::uint8_t> has(n, 0);
  std::vector<double> reach(n, 0.0);  // the cell's farthest vertex from its particle
  double reach_max = 0;
  for (std::size_t q = 0; q < n; ++q) {
    const Polygon& c = cells.cell[q];
    if (c.x.empty()) continue;
    has[q] = 1;
    for (std::size_t k = 0; k < c.x.size(); ++k) reach[q] = std::max(reach[q], std::hypot(c.x[k] - p.x[q], c.y[k] - p.y[q]));
    reach_max = std::max(reach_max, reach[q]);
  }
  const double rmax = largest_radius(p);
  const Grid g = make_grid(p, has, rmax > 0 ? 2.0 * rmax : 1.0);
  std::vector<double> w(b.size(), 0.0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k] || g.bucket.empty()) continue;
    const std::size_t i = b.i[k], j = b.j[k];
    const double mx = 0.5 * (p.x[i] + p.x[j]), my = 0.5 * (p.y[i] + p.y[j]);
    const double half = 0.5 * std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]), R = half + reach_max;
    // Every cell that can meet the segment has its particle within half + reach of the midpoint.
    for (int r = g.row(my - R); r <= g.row(my + R); ++r)
      for (int c = g.col(mx - R); c <= g.col(mx + R); ++c)
        for (std::int32_t q : g.at(c, r)) {
          const std::size_t s = std::size_t(q);
          if (std::hypot(p.x[s] - mx, p.y[s] - my) > half + reach[s] * (1 + 1e-12)) continue;
          w[k] += segment_fraction_in_polygon(p.x[i], p.y[i], p.x[j], p.y[j], cells.cell[s]);
        }
    if (w[k] < 1e-12) w[k] = 0.0;
    if (std::abs(w[k] - 1.0) < 1e-12) w[k] = 1.0;
  }
  return w;
}

}  // namespace granlab::network
