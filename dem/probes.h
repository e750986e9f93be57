// The region-velocity probe: the mean of one velocity component over each of a few
// particle sets, sampled by a run (dem/simulation.h).
#pragma once
#include <cstdint>
#include <vector>

#include "dem/world.h"

namespace granlab::dem {

struct RegionProbe {
  std::vector<std::vector<std::int32_t>> regions;
  std::vector<double> region_height_m;  // centre of each region
  int component = 1;                    // 0: vx, 1: vy
};

// Regions: `count` equal horizontal bands over the free particles, bottom to top. Heights
// are measured from the lowest particle centre (free or not).
RegionProbe horizontal_regions(const World& w, int count, int component);

}  // namespace granlab::dem
