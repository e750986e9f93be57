#include "dem/state.h"

#include "dem/fields.h"

#include <algorithm>
#include <cmath>

namespace granlab::dem {

void Particles::resize(std::size_t n) {
  const std::size_t old = size();
  for_each_particle_field([&](const Field&, auto& v) { v.resize(n); }, *this);
  if (n > old) std::fill(group.begin() + std::ptrdiff_t(old), group.end(), -1);  // no group
}

void Particles::add(double px, double py, double radius, double density_kg_m3) {
  const std::size_t k = size();
  resize(k + 1);
  x[k] = px;
  y[k] = py;
  r[k] = radius;
  m[k] = density_kg_m3 * M_PI * radius * radius;
  I[k] = 0.5 * m[k] * radius * radius;
  inv_m[k] = 1.0 / m[k];
  inv_I[k] = 1.0 / I[k];
}

std::size_t Bonds::count_intact() const {
  return static_cast<std::size_t>(std::count(broken.begin(), broken.end(), 0));
}

}  // namespace granlab::dem
