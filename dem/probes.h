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

// The reaction on a group: minus the sum of its members' forces, the force the drive must
// apply to move it as it moves (N/m).
struct Reaction {
  double x = 0, y = 0;
};
Reaction group_reaction(const Particles& p, const std::vector<std::int32_t>& members);

// The reaction's extremes per component, with their times, over every step (a peak between
// samples is not lost: a break can take a few steps). Tension tests read max, compression
// tests min.
struct ReactionExtreme {
  double N_m = 0, time_s = 0;
};
struct ReactionPeak {
  ReactionExtreme max_x, min_x, max_y, min_y;
  void update(const Reaction& r, double time_s) {
    if (r.x > max_x.N_m) max_x = {r.x, time_s};
    if (r.x < min_x.N_m) min_x = {r.x, time_s};
    if (r.y > max_y.N_m) max_y = {r.y, time_s};
    if (r.y < min_y.N_m) min_y = {r.y, time_s};
  }
  // The four by name, for every writer and reader.
  template <class F>
  void each(F&& f) {
    f("max_x", max_x), f("min_x", min_x), f("max_y", max_y), f("min_y", min_y);
  }
};

}  // namespace granlab::dem
