#include "continuum/mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace granlab::continuum {

double outline_height(const std::vector<Eigen::Vector2d>& top, double x) {
  if (x <= top.front().x()) return top.front().y();
  for (std::size_t k = 1; k < top.size(); ++k)
    if (x <= top[k].x()) {
      const double s = (x - top[k - 1].x()) / (top[k].x() - top[k - 1].x());
      return (1 - s) * top[k - 1].y() + s * top[k].y();
    }
  return top.back().y();
}

namespace {

// Node (i, j) at x = xs[i], y = eta[j] * y_top(x); eta ascending from 0 to 1.
Mesh mapped_grid(const std::vector<double>& xs, const std::vector<double>& eta,
                 const std::vector<Eigen::Vector2d>& top, Pattern pattern) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(eta.size()) - 1;
  if (nx < 1 || ny < 1 || top.size() < 2) throw InputError("mesh: need at least one cell each way and an outline of >= 2 points");
  for (std::size_t k = 0; k < top.size(); ++k) {
    if (top[k].y() <= 0) throw InputError("mesh: outline height must be > 0");
    if (k > 0 && top[k].x() <= top[k - 1].x()) throw InputError("mesh: outline x must increase");
  }
  for (int i = 1; i <= nx; ++i)
    if (xs[i] <= xs[i - 1]) throw InputError("mesh: grid x must increase");
  for (int j = 1; j <= ny; ++j)
    if (eta[j] <= eta[j - 1]) throw InputError("mesh: grid y must increase");
  Mesh m;
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.x.emplace_back(xs[i], outline_height(top, xs[i]) * eta[j]);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (pattern == Pattern::kCrossed) {
        const int o = m.num_nodes();
        m.x.push_back(0.25 * (m.x[a] + m.x[b] + m.x[c] + m.x[d]));
        m.tri.push_back({a, b, o});
        m.tri.push_back({b, c, o});
        m.tri.push_back({c, d, o});
        m.tri.push_back({d, a, o});
      } else if ((i + j) % 2 == 0) {
        m.tri.push_back({a, b, c});
        m.tri.push_back({a, c, d});
      } else {
        m.tri.push_back({a, b, d});
        m.tri.push_back({b, c, d});
      }
    }
  return m;
}

std::vector<double> uniform(double length, int n) {
  std::vector<double> v(n + 1);
  for (int i = 0; i <= n; ++i) v[i] = length * i / n;
  return v;
}

}  // namespace

Mesh block_under_outline(double W, const std::vector<Eigen::Vector2d>& top, int nx, int ny, Pattern pattern) {
  if (nx < 1 || ny < 1 || !(W > 0)) throw InputError("mesh: need nx, ny >= 1 and width > 0");
  return mapped_grid(uniform(W, nx), uniform(1.0, ny), top, pattern);
}

Mesh rectangle(double W, double H, int nx, int ny, Pattern pattern) {
  return block_under_outline(W, {{0.0, H}, {W, H}}, nx, ny, pattern);
}

Mesh grid(const std::vector<double>& xs, const std::vector<double>& ys, Pattern pattern) {
  if (xs.size() < 2 || ys.size() < 2) throw InputError("mesh: grid needs at least two lines each way");
  const double H = ys.back();
  std::vector<double> eta(ys.size());
  for (std::size_t j = 0; j < ys.size(); ++j) eta[j] = ys[j] / H;
  return mapped_grid(xs, eta, {{xs.front(), H}, {xs.back(), H}}, pattern);
}

std::vector<double> graded_axis(double L, double lo, double hi, double hf, double hc, double growth) {
  if (!(0 <= lo && lo < hi && hi <= L && hf > 0 && hc >= hf && growth >= 1.0))
    throw InputError("mesh: graded axis needs 0 <= fine_lo < fine_hi <= length, 0 < h_fine <= h_coarse, growth >= 1");
  // Spacings from a fine edge out over a distance d, ending exactly at d.
  auto outward = [&](double d) {
    std::vector<double> h;
    double sum = 0.0, step = hf;
    while (sum + step < d - 0.5 * step) {
      step = std::min(step * growth, hc);
      h.push_back(step);
      sum += step;
    }
    if (h.empty()) h.push_back(d), sum = d;
    for (double& s : h) s *= d / sum;
    return h;
  };
  std::vector<double> x;
  if (lo > 0) {
    const auto h = outward(lo);
    x.push_back(0.0);
    for (auto it = h.rbegin(); it != h.rend(); ++it) x.push_back(x.back() + *it);
    x.back() = lo;
  } else {
    x.push_back(0.0);
  }
  const int n = std::max(1, static_cast<int>(std::lround((hi - lo) / hf)));
  for (int i = 1; i <= n; ++i) x.push_back(lo + (hi - lo) * i / n);
  if (hi < L) {
    for (double s : outward(L - hi)) x.push_back(x.back() + s);
    x.back() = L;
  }
  return x;
}

double triangle_area(const Mesh& m, int e) {
  const auto& t = m.tri[e];
  const Eigen::Vector2d p = m.x[t[1]] - m.x[t[0]], q = m.x[t[2]] - m.x[t[0]];
  return 0.5 * (p.x() * q.y() - p.y() * q.x());
}

CrackSeam add_crack_seam(Mesh& m, double y, double xl, double xr, double tol) {
  CrackSeam s;
  s.y_m = y;
  std::vector<std::pair<double, int>> face;
  for (int n = 0; n < m.num_nodes(); ++n) {
    if (std::abs(m.x[n].y() - y) > tol) continue;
    const double x = m.x[n].x();
    if (std::abs(x - xl) <= tol) s.tip_left = n;
    else if (std::abs(x - xr) <= tol) s.tip_right = n;
    else if (x > xl && x < xr) face.emplace_back(x, n);
  }
  if (s.tip_left < 0 || s.tip_right < 0 || xr <= xl) {
    std::ostringstream msg;
    msg << "crack: tips (" << xl << ", " << y << ") and (" << xr << ", " << y
        << ") must lie on mesh nodes; choose the resolution so the crack line is a row of nodes";
    throw InputError(msg.str());
  }
  std::sort(face.begin(), face.end());
  std::vector<int> copy(m.num_nodes(), -1);
  for (const auto& [x, n] : face) {
    copy[n] = m.num_nodes();
    s.lower.push_back(n);
    s.upper.push_back(m.num_nodes());
    m.x.push_back(m.x[n]);
  }
  for (auto& t : m.tri) {
    const double yc = (m.x[t[0]].y() + m.x[t[1]].y() + m.x[t[2]].y()) / 3.0;
    if (yc <= y) continue;
    for (int& n : t)
      if (n < static_cast<int>(copy.size()) && copy[n] >= 0) n = copy[n];
  }
  return s;
}

std::vector<int> nodes_in_box(const Mesh& m, double xmin, double xmax, double ymin, double ymax, double tol) {
  std::vector<int> out;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const auto& p = m.x[n];
    if (p.x() >= xmin - tol && p.x() <= xmax + tol && p.y() >= ymin - tol && p.y() <= ymax + tol) out.push_back(n);
  }
  return out;
}

std::vector<int> bottom_nodes(const Mesh& m, double tol) {
  std::vector<int> out;
  for (int n = 0; n < m.num_nodes(); ++n)
    if (m.x[n].y() <= tol) out.push_back(n);
  return out;
}

std::vector<int> top_nodes(const Mesh& m, const std::vector<Eigen::Vector2d>& top, double tol) {
  std::vector<int> out;
  for (int n = 0; n < m.num_nodes(); ++n)
    if (m.x[n].y() >= outline_height(top, m.x[n].x()) - tol) out.push_back(n);
  return out;
}

}  // namespace granlab::continuum
