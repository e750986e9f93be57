#include "dem/probes.h"

#include <algorithm>
#include <cmath>

namespace granlab::dem {

RegionProbe horizontal_regions(const World& w, int count, int component) {
  RegionProbe probe;
  probe.component = component;
  if (count <= 0) return probe;
  double ylo = HUGE_VAL, yhi = -HUGE_VAL, base = HUGE_VAL;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    base = std::min(base, w.p.y[k]);
    if (w.p.inv_m[k] == 0) continue;
    ylo = std::min(ylo, w.p.y[k]);
    yhi = std::max(yhi, w.p.y[k]);
  }
  probe.regions.assign(std::size_t(count), {});
  const double h = (yhi - ylo) / count;
  for (std::size_t k = 0; k < w.p.size(); ++k) {
    if (w.p.inv_m[k] == 0) continue;
    const int r = std::min(count - 1, int((w.p.y[k] - ylo) / h));
    probe.regions[std::size_t(r)].push_back(std::int32_t(k));
  }
  for (int r = 0; r < count; ++r) probe.region_height_m.push_back(ylo + (r + 0.5) * h - base);
  return probe;
}

Reaction group_reaction(const Particles& p, const std::vector<std::int32_t>& members) {
  Reaction r;
  for (int k : members) r.x -= p.fx[k], r.y -= p.fy[k];
  return r;
}

}  // namespace granlab::dem
