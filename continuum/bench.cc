#include "continuum/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "continuum/elastic_operator.h"
#include "continuum/modal_wave.h"
#include "core/errors.h"

#ifdef _OPENMP
#include "core/threads.h"
#endif

namespace granlab::continuum {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

double ns_per_element_update(int nx, int ny, int repetitions, int threads) {
  if (nx < 1 || ny < 1 || repetitions < 1 || threads < 0) throw InputError("bench: need nx, ny, repetitions >= 1, threads >= 0");
#ifdef _OPENMP
  const int saved_threads = threads::max_threads();
  if (threads > 0) threads::set_max_threads(threads);
#endif
  const Mesh mesh = rectangle(1.0, static_cast<double>(ny) / nx, nx, ny, Pattern::kUnionJack);
  const ElasticOperator elastic(mesh, isotropic(2.92e9, 0.27, 1670.0, Plane::kStrain));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uni(-1e-6, 1e-6);
  Vec u(mesh.num_dofs()), f(mesh.num_dofs());
  for (int d = 0; d < u.size(); ++d) u[d] = uni(rng);
  elastic.internal_force(u, f);  // warm the caches
  std::vector<double> trial(5);
  double sink = 0.0;
  for (double& s : trial) {
    const auto start = Clock::now();
    for (int r = 0; r < repetitions; ++r) {
      elastic.internal_force(u, f);
      sink += f[r % f.size()];
    }
    s = seconds_since(start);
  }
#ifdef _OPENMP
  threads::set_max_threads(saved_threads);
#endif
  if (!std::isfinite(sink)) throw UnstableError("bench: non-finite internal force");
  std::nth_element(trial.begin(), trial.begin() + 2, trial.end());
  return 1e9 * trial[2] / (static_cast<double>(repetitions) * mesh.tri.size());
}

std::vector<MeshTradeoff> mesh_tradeoff(const PlaneElasticity& material, const std::vector<int>& elements_per_wavelength,
                                        double dt_fraction) {
  std::vector<MeshTradeoff> out;
  for (int epw : elements_per_wavelength) {
    ModalWaveOptions o;
    o.elements_per_wavelength = epw;
    o.dt_fraction = dt_fraction;
    const auto start = Clock::now();
    const ModalWaveResult r = modal_wave_speed(material, o);
    out.push_back({epw, std::abs(r.relative_error), seconds_since(start)});
  }
  return out;
}

}  // namespace granlab::continuum
