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

// The deposition's fixed quantities, derived once from the spec.
struct Deposition {
  double W = 0, inflate = 0;
  double rc_max = 0;          // largest contact radius during the deposition
  double pitch = 0;           // of the starting grid
  int cols = 0;
  ContactParams cp;
  double dt = 0, drop_h = 0, t_fall = 0;
  std::size_t max_steps = 0;
  double local_damping = 0.2;
};

Deposition plan_deposition(const DepositSpec& spec, double R, double rho) {
  Deposition d;
  d.W = spec.width_m;
  d.inflate = spec.inflate_m;
  d.rc_max = R * (1.0 + spec.radius_spread) + 0.5 * d.inflate;
  if (d.W < 4.0 * d.rc_max) throw InputError("sample.deposit.width_m: the box must be at least 4 radii wide");
  // A loose jittered grid (no overlaps), columns of pitch 2.4 rc_max.
  d.pitch = 2.4 * d.rc_max;
  d.cols = std::max(1, int((d.W - 2.0 * d.rc_max) / d.pitch) + 1);
  const double m_min = rho * M_PI * std::pow(R * (1.0 - spec.radius_spread), 2);
  // Stiff enough that the weight of the whole column compresses a contact by under 1 % of
  // the inflation: k_n >= 100 rho g (area of the column per unit width) R / inflate.
  const double column_weight = rho * 9.81 * M_PI * R * R * double(spec.count) * 2.0 * R / d.W;
  d.cp.kn_N_m = std::max(1e5, 100.0 * column_weight / std::max(d.inflate, 1e-3 * R));
  d.cp.kt_N_m = 0.5 * d.cp.kn_N_m;
  d.cp.damping_ratio = 0.3;
  d.cp.friction = spec.friction;
  d.cp.skin_m = 0.3 * R;
  d.dt = 0.2 * std::sqrt(m_min / d.cp.kn_N_m);
  d.drop_h = d.rc_max + (spec.count / d.cols + 1) * d.pitch;
  d.t_fall = std::sqrt(2.0 * d.drop_h / 9.81);
  const double t_max = spec.settle_time_s > 0 ? spec.settle_time_s : 6.0 * d.t_fall;
  d.max_steps = std::size_t(t_max / d.dt);
  return d;
}

// The disks on the starting grid, seeded, at their inflated contact radius.
void place_on_grid(Particles& p, const DepositSpec& spec, const Deposition& d, double R, double rho) {
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  p = Particles{};
  for (int k = 0; k < spec.count; ++k) {
    const int row = k / d.cols, col = k % d.cols;
    const double r = R * (1.0 + spec.radius_spread * (2.0 * uni(rng) - 1.0));
    const double jitter = 0.15 * (d.pitch - 2.0 * d.rc_max) * (2.0 * uni(rng) - 1.0);
    p.add(d.rc_max + col * d.pitch + jitter + 0.5 * (row % 2) * 0.2 * d.pitch, d.rc_max + row * d.pitch, r, rho);
  }
  for (std::size_t k = 0; k < p.size(); ++k) p.r[k] += 0.5 * d.inflate;
}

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

// Contacts, walls, gravity and Cundall's local damping of the deposition.
void deposition_forces(Particles& p, ContactState& cs, const Deposition& d) {
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.t.begin(), p.t.end(), 0.0);
  add_contact_forces(p, cs, d.cp, d.dt);
  add_wall_forces(p, d.W, d.cp);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.fy[k] -= p.m[k] * 9.81;
    auto damp = [&](double& f, double v) { f -= d.local_damping * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0)); };
    damp(p.fx[k], p.vx[k]);
    damp(p.fy[k], p.vy[k]);
    damp(p.t[k], p.w[k]);
  }
}

// Velocity Verlet under gravity until, after the fall, every disk is slower than 1e-4 of
// the free-fall speed of the drop. Returns the steps taken.
std::size_t settle(Particles& p, const Deposition& d) {
  const double dt = d.dt;
  ContactState cs;
  deposition_forces(p, cs, d);
  const double v_rest = 1e-4 * std::sqrt(2.0 * 9.81 * d.drop_h);
  std::size_t step = 0;
  for (; step < d.max_steps; ++step) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.vx[k] += 0.5 * dt * p.fx[k] * p.inv_m[k];
      p.vy[k] += 0.5 * dt * p.fy[k] * p.inv_m[k];
      p.w[k] += 0.5 * dt * p.t[k] * p.inv_I[k];
      p.x[k] += dt * p.vx[k];
      p.y[k] += dt * p.vy[k];
      p.phi[k] += dt * p.w[k];
    }
    deposition_forces(p, cs, d);
    double vmax2 = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.vx[k] += 0.5 * dt * p.fx[k] * p.inv_m[k];
      p.vy[k] += 0.5 * dt * p.fy[k] * p.inv_m[k];
      p.w[k] += 0.5 * dt * p.t[k] * p.inv_I[k];
      vmax2 = std::max(vmax2, p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
    }
    if (double(step) * dt > d.t_fall && vmax2 < v_rest * v_rest) break;
  }
  return step;
}

// The smallest surface gap between any two disks (pairs further apart in x than four
// contact radii cannot be the closest).
double smallest_gap(const Particles& p, double rc_max) {
  double min_gap = HUGE_VAL;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      const double dx = p.x[b] - p.x[a];
      if (std::abs(dx) > 4.0 * rc_max) continue;
      min_gap = std::min(min_gap, std::hypot(dx, p.y[b] - p.y[a]) - p.r[a] - p.r[b]);
    }
  return min_gap;
}

}  // namespace

DepositReport deposit_sample(World& w, const DepositSpec& spec, double R, double rho) {
  const Deposition d = plan_deposition(spec, R, rho);
  Particles& p = w.p;
  place_on_grid(p, spec, d, R, rho);
  DepositReport rep;
  rep.steps = settle(p, d);
  rep.settle_time_s = double(rep.steps) * d.dt;
  // Back to the true radii, at rest and unrotated.
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.r[k] -= 0.5 * d.inflate;
    p.vx[k] = p.vy[k] = p.w[k] = p.phi[k] = 0.0;
    p.fx[k] = p.fy[k] = p.t[k] = 0.0;
  }
  // The guarantee: no two disks touch.
  rep.min_gap_m = smallest_gap(p, d.rc_max);
  if (!(rep.min_gap_m > 0))
    throw InputError("sample.deposit: the deposited disks touch (smallest gap " + std::to_string(rep.min_gap_m) +
                     " m); raise sample.deposit.inflate_m");
  measure_packing(p, d.W, rep.height_m, rep.porosity);
  return rep;
}

}  // namespace granlab::dem
