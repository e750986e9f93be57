#include "dem/contact.h"

#include <algorithm>
#include <cmath>

namespace granlab::dem {

void set_bonded_pairs(ContactState& cs, const Bonds& b) {
  cs.bonded.clear();
  for (std::size_t k = 0; k < b.size(); ++k)
    if (!b.broken[k]) cs.bonded.push_back(pair_key(b.i[k], b.j[k]));
  std::sort(cs.bonded.begin(), cs.bonded.end());
  cs.stale = true;
}

namespace {

bool needs_rebuild(const Particles& p, const ContactState& cs, double skin) {
  if (cs.stale || cs.x_ref.size() != p.size()) return true;
  const double limit2 = 0.25 * skin * skin;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double dx = p.x[k] - cs.x_ref[k], dy = p.y[k] - cs.y_ref[k];
    if (dx * dx + dy * dy > limit2) return true;
  }
  return false;
}

void rebuild(const Particles& p, ContactState& cs, double skin) {
  const std::size_t n = p.size();
  double xmin = p.x[0], xmax = p.x[0], ymin = p.y[0], ymax = p.y[0], rmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, p.x[k]);
    xmax = std::max(xmax, p.x[k]);
    ymin = std::min(ymin, p.y[k]);
    ymax = std::max(ymax, p.y[k]);
    rmax = std::max(rmax, p.r[k]);
  }
  const double h = 2.0 * rmax + skin;
  const int nx = std::max(1, int((xmax - xmin) / h) + 1), ny = std::max(1, int((ymax - ymin) / h) + 1);
  cs.cell_head.assign(std::size_t(nx) * ny, -1);
  cs.cell_next.assign(n, -1);
  auto cell_of = [&](std::size_t k, int& cx, int& cy) {
    cx = std::min(nx - 1, int((p.x[k] - xmin) / h));
    cy = std::min(ny - 1, int((p.y[k] - ymin) / h));
  };
  for (std::size_t k = 0; k < n; ++k) {
    int cx, cy;
    cell_of(k, cx, cy);
    const std::size_t c = std::size_t(cy) * nx + cx;
    cs.cell_next[k] = cs.cell_head[c];
    cs.cell_head[c] = int(k);
  }
  std::vector<std::uint64_t> pairs;
  for (std::size_t k = 0; k < n; ++k) {
    int cx, cy;
    cell_of(k, cx, cy);
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        const int qx = cx + ox, qy = cy + oy;
        if (qx < 0 || qy < 0 || qx >= nx || qy >= ny) continue;
        for (int m = cs.cell_head[std::size_t(qy) * nx + qx]; m >= 0; m = cs.cell_next[m]) {
          if (std::size_t(m) <= k) continue;
          const double dx = p.x[m] - p.x[k], dy = p.y[m] - p.y[k];
          const double reach = p.r[k] + p.r[m] + skin;
          if (dx * dx + dy * dy > reach * reach) continue;
          const std::uint64_t key = pair_key(std::uint32_t(k), std::uint32_t(m));
          if (std::binary_search(cs.bonded.begin(), cs.bonded.end(), key)) continue;
          pairs.push_back(key);
        }
      }
  }
  std::sort(pairs.begin(), pairs.end());
  // Carry the tangential springs of surviving pairs over (both lists are sorted).
  // and the dashpot forces the ledger's trapezoid needs.
  std::vector<double> xi(pairs.size(), 0.0), fdx(pairs.size(), 0.0), fdy(pairs.size(), 0.0);
  for (std::size_t a = 0, o = 0; a < pairs.size() && o < cs.pair.size();) {
    if (pairs[a] == cs.pair[o]) {
      xi[a] = cs.xi[o], fdx[a] = cs.fdx[o], fdy[a] = cs.fdy[o];
      ++a, ++o;
    } else if (pairs[a] < cs.pair[o]) {
      ++a;
    } else {
      ++o;
    }
  }
  cs.pair.swap(pairs);
  cs.xi.swap(xi);
  cs.fdx.swap(fdx);
  cs.fdy.swap(fdy);
  cs.x_ref = p.x;
  cs.y_ref = p.y;
  cs.stale = false;
  ++cs.builds;
}

}  // namespace

void add_contact_forces(Particles& p, ContactState& cs, const ContactParams& cp, double dt) {
  if (p.size() == 0) return;
  if (needs_rebuild(p, cs, cp.skin_m)) rebuild(p, cs, cp.skin_m);
  cs.energy = 0.0;
  for (std::size_t k = 0; k < cs.pair.size(); ++k) {
    const int i = int(cs.pair[k] >> 32), j = int(cs.pair[k] & 0xffffffffu);
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double d2 = dx * dx + dy * dy, rs = p.r[i] + p.r[j];
    const double dvx = p.vx[j] - p.vx[i], dvy = p.vy[j] - p.vy[i];
    // The pair a step ago, x_n = x_n+1 - v_n+1/2 dt: whether its normal spring was on.
    const double px = dx - dvx * dt, py = dy - dvy * dt, p2 = px * px + py * py;
    if (d2 >= rs * rs) {
      // Separated: the last half of the dashpot's trapezoid, and the tangential spring (at
      // most mu f_n / k_t, small as f_n fades) released as a loss.
      cs.dissipated -= 0.5 * dt * (cs.fdx[k] * dvx + cs.fdy[k] * dvy);
      cs.dissipated += 0.5 * cp.kt_N_m * cs.xi[k] * cs.xi[k];
      cs.xi[k] = cs.fdx[k] = cs.fdy[k] = 0.0;
      if (p2 < rs * rs) {
        // It separated within this step: the spring's trapezoid -dt/2 F_n . dv against its
        // energy k delta_n^2 / 2 returned (docs/physics.md section 5.5).
        const double d0 = std::sqrt(p2), delta0 = rs - d0;
        cs.onset += -0.5 * dt * cp.kn_N_m * delta0 * (px * dvx + py * dvy) / d0 + 0.5 * cp.kn_N_m * delta0 * delta0;
      }
      continue;
    }
    const double d = std::sqrt(d2), nx = dx / d, ny = dy / d, tx = -ny, ty = nx;
    const double delta = rs - d;
    // It touched within this step: the spring's trapezoid -dt/2 F_n+1 . dv against the energy
    // k delta^2 / 2 it now holds.
    if (p2 >= rs * rs)
      cs.onset += -0.5 * dt * cp.kn_N_m * delta * (nx * dvx + ny * dvy) - 0.5 * cp.kn_N_m * delta * delta;
    const double v_n = dvx * nx + dvy * ny;
    const double v_t = dvx * tx + dvy * ty - (p.w[i] * p.r[i] + p.w[j] * p.r[j]);
    // Critical damping of the pair's normal spring: 2 sqrt(k m_eff).
    const double m_eff = p.m[i] * p.m[j] / (p.m[i] + p.m[j]);
    const double c_n = 2.0 * cp.damping_ratio * std::sqrt(cp.kn_N_m * m_eff);
    // The dashpot never pulls: on a fast separation it only cancels the spring.
    const double f_spring = cp.kn_N_m * delta, f_n = std::max(0.0, f_spring - c_n * v_n);
    // Its loss is the trapezoid -dt/2 (F_d,n + F_d,n+1) . v_n+1/2 of the force it applied, as
    // for the local damping: the form that keeps the ledger closed under velocity Verlet
    // (docs/physics.md section 5.5). v here is the half-step velocity.
    const double fd = f_n - f_spring;
    cs.dissipated -= 0.5 * dt * ((cs.fdx[k] + fd * nx) * dvx + (cs.fdy[k] + fd * ny) * dvy);
    cs.fdx[k] = fd * nx, cs.fdy[k] = fd * ny;
    const double xi0 = cs.xi[k];
    double xi = xi0 + v_t * dt;
    double f_t = -cp.kt_N_m * xi;
    const double limit = cp.friction * f_n;
    if (std::abs(f_t) > limit) {
      // Slip from the trial xi to xi_s: the friction force's trapezoid over the slip,
      // k_t (xi - xi_s) (xi_s + xi_n) / 2, the loss that keeps the ledger closed with the
      // work velocity Verlet does (docs/physics.md section 5.5; the spring energy lost at fixed
      // displacement, k_t (xi^2 - xi_s^2) / 2, over-books sustained sliding at first order).
      const double f_s = std::copysign(limit, f_t), xi_s = -f_s / cp.kt_N_m;
      cs.dissipated += 0.5 * cp.kt_N_m * (xi - xi_s) * (xi_s + xi0);
      f_t = f_s;
      xi = xi_s;
    }
    cs.xi[k] = xi;
    const double Fx = f_n * nx + f_t * tx, Fy = f_n * ny + f_t * ty;
    p.fx[j] += Fx;
    p.fy[j] += Fy;
    p.fx[i] -= Fx;
    p.fy[i] -= Fy;
    p.t[i] -= p.r[i] * f_t;
    p.t[j] -= p.r[j] * f_t;
    cs.energy += 0.5 * cp.kn_N_m * delta * delta + 0.5 * cp.kt_N_m * xi * xi;
  }
}

double add_contact_spring(Particles& p, const ContactParams& cp, int i, int j) {
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
  const double d = std::sqrt(dx * dx + dy * dy), delta = p.r[i] + p.r[j] - d;
  if (!(delta > 0)) return 0.0;
  const double f = cp.kn_N_m * delta / d;
  p.fx[j] += f * dx, p.fy[j] += f * dy;
  p.fx[i] -= f * dx, p.fy[i] -= f * dy;
  return 0.5 * cp.kn_N_m * delta * delta;
}

}  // namespace granlab::dem
