#include "continuum/modal_wave.h"

#include <cmath>
#include <vector>

#include "continuum/explicit_dynamics.h"
#include "core/errors.h"

namespace granlab::continuum {

ModalWaveResult modal_wave_speed(const PlaneElasticity& material, const ModalWaveOptions& o) {
  if (o.elements_per_wavelength < 4 || o.elements_per_wavelength % 2 != 0 || o.elements_across < 1 || o.half_periods < 2 ||
      !(o.length_m > 0) || !(o.dt_fraction > 0))
    throw InputError("modal wave: need an even elements_per_wavelength >= 4, elements_across >= 1, half_periods >= 2, length > 0, dt_fraction > 0");
  // 1. Mesh: square cells, L along y.
  const double L = o.length_m;
  const int ny = o.elements_per_wavelength / 2;
  const double h = L / ny, W = o.elements_across * h, tol = 1e-9 * h;
  const Mesh mesh = rectangle(W, L, o.elements_across, ny, o.pattern);
  const ElasticOperator elastic(mesh, material);
  const bool p = o.kind == WaveKind::kP;
  const int comp = p ? 1 : 0, other = 1 - comp;

  // 2. Ends held in the wave component, long sides held in the other one.
  Boundary bc;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const auto& x = mesh.x[n];
    if (x.y() < tol || x.y() > L - tol) bc.fixed_dofs.push_back(2 * n + comp);
    if (x.x() < tol || x.x() > W - tol) bc.fixed_dofs.push_back(2 * n + other);
  }
  ElasticDynamics op(elastic, bc, Damping{});

  // 3. Released from the mode shape, at rest.
  const double pi = std::acos(-1.0), k = pi / L;
  const Vec& m = elastic.lumped_mass();
  Vec u = Vec::Zero(mesh.num_dofs()), v = Vec::Zero(mesh.num_dofs()), phi = Vec::Zero(mesh.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n) phi[2 * n + comp] = std::sin(k * mesh.x[n].y());
  u = 1e-6 * phi;
  const Vec w = m.cwiseProduct(phi) / m.cwiseProduct(phi).dot(phi);

  ModalWaveResult r;
  r.elements = static_cast<int>(mesh.tri.size());
  r.expected_m_s = p ? p_speed_y(material) : s_speed(material);
  r.dt_s = o.dt_fraction * elastic.stable_step();
  const double T_guess = 2 * L / r.expected_m_s;
  const long max_steps = static_cast<long>(std::ceil(1.5 * (o.half_periods + 1) * 0.5 * T_guess / r.dt_s)) + 10;

  // 4. Step and collect zero crossings of q(t).
  CentralDifference cd;
  double t = 0.0;
  cd.init(op, u, v, t);
  std::vector<double> crossing;
  double q_prev = w.dot(u);
  long n = 0;
  while (static_cast<int>(crossing.size()) < o.half_periods && n < max_steps) {
    cd.step(u, v, t, r.dt_s);
    ++n;
    const double q = w.dot(u);
    if (!std::isfinite(q)) break;
    if ((q_prev > 0) != (q > 0)) crossing.push_back(t - r.dt_s * q / (q - q_prev));
    q_prev = q;
  }
  r.steps = n;
  if (static_cast<int>(crossing.size()) < o.half_periods)
    throw UnstableError("modal wave: the mode did not oscillate (" + std::to_string(crossing.size()) + " zero crossings in " +
                        std::to_string(n) + " steps); time step above the stable step?");
  // 5. Least-squares slope of crossing time against crossing index: T / 2.
  const double N = static_cast<double>(crossing.size());
  double sj = 0, st = 0, sjj = 0, sjt = 0;
  for (std::size_t j = 0; j < crossing.size(); ++j) sj += j, st += crossing[j], sjj += double(j) * j, sjt += j * crossing[j];
  r.period_s = 2.0 * (N * sjt - sj * st) / (N * sjj - sj * sj);
  r.speed_m_s = 2.0 * L / r.period_s;
  r.relative_error = r.speed_m_s / r.expected_m_s - 1.0;
  return r;
}

}  // namespace granlab::continuum
