#include "dem/bond_kernel.h"

#include <cmath>

namespace granlab::dem {

namespace {
// Wraps an angle increment into (-pi, pi]: the bond line turns far less than pi per step.
inline double wrap(double a) {
  if (a > M_PI) return a - 2.0 * M_PI;
  if (a <= -M_PI) return a + 2.0 * M_PI;
  return a;
}
}  // namespace

BondStrain bond_strain(const Particles& p, const Bonds& b, std::size_t k) {
  const int i = b.i[k], j = b.j[k];
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
  const double d = std::sqrt(dx * dx + dy * dy);
  BondStrain s;
  s.u_n = d - b.d0[k];
  s.u_s = (p.r[i] + p.r[j]) * (b.theta[k] - b.theta0[k]) - (p.r[i] * p.phi[i] + p.r[j] * p.phi[j]);
  s.dpsi = p.phi[j] - p.phi[i];
  return s;
}

double add_bond_forces(Particles& p, Bonds& b) {
  double energy = 0.0;
  const std::size_t nb = b.size();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict phi = p.phi.data();
  const double* __restrict r = p.r.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict tq = p.t.data();
  for (std::size_t k = 0; k < nb; ++k) {
    if (b.broken[k]) continue;
    const int i = b.i[k], j = b.j[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d;
    const double theta = b.theta[k] + wrap(std::atan2(dy, dx) - b.theta[k]);
    b.theta[k] = theta;
    const double rs = r[i] + r[j];
    const double u_n = d - b.d0[k];
    const double u_s = rs * (theta - b.theta0[k]) - (r[i] * phi[i] + r[j] * phi[j]);
    const double dpsi = phi[j] - phi[i];
    const double kn = b.kn[k], ks = b.ks[k], kr = b.kr[k];
    const double fn = -kn * u_n;            // along n, on j
    const double ft = -ks * u_s * rs / d;   // along t, on j
    const double Fx = fn * nx - ft * ny, Fy = fn * ny + ft * nx;
    fx[j] += Fx;
    fy[j] += Fy;
    fx[i] -= Fx;
    fy[i] -= Fy;
    const double ts = ks * u_s, tr = kr * dpsi;
    tq[i] += ts * r[i] + tr;
    tq[j] += ts * r[j] - tr;
    energy += 0.5 * (kn * u_n * u_n + ks * u_s * u_s + kr * dpsi * dpsi);
  }
  return energy;
}

double bond_energy(const Particles& p, const Bonds& b) {
  double energy = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const BondStrain s = bond_strain(p, b, k);
    energy += 0.5 * (b.kn[k] * s.u_n * s.u_n + b.ks[k] * s.u_s * s.u_s + b.kr[k] * s.dpsi * s.dpsi);
  }
  return energy;
}

}  // namespace granlab::dem
