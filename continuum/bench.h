// Cost and accuracy of the continuum solver, for `granlab bench`: the explicit
// internal-force kernel's time per element, and mesh resolution against wave-speed error and
// run time. Wall-clock numbers; nothing here asserts on them.
#pragma once
#include <vector>

#include "continuum/material.h"

namespace granlab::continuum {

// ns per element per call of ElasticOperator::internal_force on an nx x ny union-jack
// rectangle (2 nx ny elements), isotropic plane strain, a random displacement field. Each of
// 5 trials times `repetitions` calls; the median trial is returned. threads > 0 sets the
// OpenMP thread count for the measurement (restored afterwards); 0 uses the current setting.
double ns_per_element_update(int nx, int ny, int repetitions, int threads = 0);

// One point of the mesh-size trade-off: the standing-wave P speed (modal_wave.h) at this
// resolution, its relative error |c / c_l - 1| and the wall time of the run.
struct MeshTradeoff {
  int elements_per_wavelength;
  double error, seconds;
};
std::vector<MeshTradeoff> mesh_tradeoff(const PlaneElasticity& material, const std::vector<int>& elements_per_wavelength,
                                        double dt_fraction = 0.5);

}  // namespace granlab::continuum
