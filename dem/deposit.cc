#include "dem/deposit.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/errors.h"
#include "dem/contact.h"

namespace granlab::dem {

void measure_packing(const Particles& p, double width_m, double& height_m, double& porosity) {
  double top = 0, area = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    top = std::max(top, p.y[k] + p.r[k]);
    area += M_PI * p.r[k] * p.r[k];
  }
  height_m = top;
  porosity = 1.0 - area / (width_m * top);
}

namespace {

// Frictionless walls at x = 0, x = W and y = 0 with the contacts' normal spring and dashpot.
void add_wall_forces(Particles& p, double W, const ContactParams& cp) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double c = 2.0 * cp.damping_ratio * std::sqrt(cp.kn_N_m * p.m[k]);
    auto push = [&](double overlap, double v_in, double& f, double sign) {
      if (overlap > 0) f += sign * std::max(0.0, cp.kn_N_m * overlap + c * v_in);
    };
    push(p.r[k] - p.x[k], -p.vx[k], p.fx[k], +1.0);
    push(p.x[k] + p.r[k] - W, p.vx[k], p.fx[k], -1.0);
    push(p.r[k] - p.y[k], -p.vy[k], p.fy[k], +1.0);
  }
}

}  // namespace

DepositReport deposit_sample(World& w, const DepositSpec& spec, double R, double rho) {
  const double W = spec.width_m, inflate = spec.inflate_m;
  const double rc_max = R * (1.0 + spec.radius_spread) + 0.5 * inflate;
  if (W < 4.0 * rc_max) throw InputError("sample.deposit.width_m: the box must be at least 4 radii wide");
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);

  // Start on a loose jittered grid (no overlaps), columns of pitch 2.4 rc_max.
  const double pitch = 2.4 * rc_max;
  const int cols = std::max(1, int((W - 2.0 * rc_max) / pitch) + 1);
  Particles& p = w.p;
  p = Particles{};
  for (int k = 0; k < spec.count; ++k) {
    const int row = k / cols, col = k % cols;
    const double r = R * (1.0 + spec.radius_spread * (2.0 * uni(rng) - 1.0));
    const double jitter = 0.15 * (pitch - 2.0 * rc_max) * (2.0 * uni(rng) - 1.0);
    p.add(rc_max + col * pitch + jitter + 0.5 * (row % 2) * 0.2 * pitch, rc_max + row * pitch, r, rho);
  }
  // Contact radius during the deposition.
  for (std::size_t k = 0; k < p.size(); ++k) p.r[k] += 0.5 * inflate;

  ContactParams cp;
  const double m_min = rho * M_PI * std::pow(R * (1.0 - spec.radius_spread), 2);
  // Stiff enough that the weight of the whole column compresses a contact by under 1 % of
  // the inflation: k_n >= 100 rho g (area of the column per unit width) R / inflate.
  const double column_weight = rho * 9.81 * M_PI * R * R * double(spec.count) * 2.0 * R / W;
  cp.kn_N_m = std::max(1e5, 100.0 * column_weight / std::max(inflate, 1e-3 * R));
  cp.kt_N_m = 0.5 * cp.kn_N_m;
  cp.damping_ratio = 0.3;
  cp.friction = spec.friction;
  cp.skin_m = 0.3 * R;
  const double dt = 0.2 * std::sqrt(m_min / cp.kn_N_m);
  const double drop_h = rc_max + (spec.count / cols + 1) * pitch;
  const double t_fall = std::sqrt(2.0 * drop_h / 9.81);
  const double t_max = spec.settle_time_s > 0 ? spec.settle_time_s : 6.0 * t_fall;
  const std::size_t max_steps = std::size_t(t_max / dt);
  const double local_damping = 0.2;

  ContactState cs;
  auto forces = [&] {
    std::fill(p.fx.begin(), p.fx.end(), 0.0);
    std::fill(p.fy.begin(), p.fy.end(), 0.0);
    std::fill(p.t.begin(), p.t.end(), 0.0);
    add_contact_forces(p, cs, cp, dt);
    add_wall_forces(p, W, cp);
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.fy[k] -= p.m[k] * 9.81;
      auto damp = [&](double& f, double v) { f -= local_damping * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0)); };
      damp(p.fx[k], p.vx[k]);
      damp(p.fy[k], p.vy[k]);
      damp(p.t[k], p.w[k]);
    }
  };
  forces();
  DepositReport rep;
  // Settled: after the fall, every disk slower than 1e-4 of the free-fall speed of the drop.
  const double v_rest = 1e-4 * std::sqrt(2.0 * 9.81 * drop_h);
  std::size_t step = 0;
  for (; step < max_steps; ++step) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.vx[k] += 0.5 * dt * p.fx[k] * p.inv_m[k];
      p.vy[k] += 0.5 * dt * p.fy[k] * p.inv_m[k];
      p.w[k] += 0.5 * dt * p.t[k] * p.inv_I[k];
      p.x[k] += dt * p.vx[k];
      p.y[k] += dt * p.vy[k];
      p.phi[k] += dt * p.w[k];
    }
    forces();
    double vmax2 = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.vx[k] += 0.5 * dt * p.fx[k] * p.inv_m[k];
      p.vy[k] += 0.5 * dt * p.fy[k] * p.inv_m[k];
      p.w[k] += 0.5 * dt * p.t[k] * p.inv_I[k];
      vmax2 = std::max(vmax2, p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
    }
    if (double(step) * dt > t_fall && vmax2 < v_rest * v_rest) break;
  }
  rep.steps = step;
  rep.settle_time_s = double(step) * dt;
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.r[k] -= 0.5 * inflate;
    p.vx[k] = p.vy[k] = p.w[k] = p.phi[k] = 0.0;
    p.fx[k] = p.fy[k] = p.t[k] = 0.0;
  }
  // The guarantee: no two disks touch.
  double min_gap = HUGE_VAL;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      const double dx = p.x[b] - p.x[a];
      if (std::abs(dx) > 4.0 * rc_max) continue;
      min_gap = std::min(min_gap, std::hypot(dx, p.y[b] - p.y[a]) - p.r[a] - p.r[b]);
    }
  rep.min_gap_m = min_gap;
  if (!(min_gap > 0))
    throw InputError("sample.deposit: the deposited disks touch (smallest gap " + std::to_string(min_gap) +
                     " m); raise sample.deposit.inflate_m");
  measure_packing(p, W, rep.height_m, rep.porosity);
  return rep;
}

}  // namespace granlab::dem
