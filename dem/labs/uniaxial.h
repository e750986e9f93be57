// Quasi-static uniaxial stiffness of a bonded sample between two grips (docs/physics.md
// section 7: the static experiment the wave-fitted law never saw).
//
// The bottom group is held (u = 0, no rotation), the top group is displaced rigidly by
// delta along y (x held, no rotation), everything else is free. Slow loading of a linear,
// undamped network is its static limit, so the stiffness comes from one linear solve of
// the bonded network's K at the bonding configuration (dem/static/static_network.h) rather than a
// damped explicit run: exact for the model, no damping or rate to choose, about a second.
//
//     sigma = F_top / W,   eps = delta / H,   stiffness = sigma / eps = F_top H / (W delta)
//
// with W the sample width and H the grip separation: the mean height of the top group's
// centres minus that of the bottom group's. For the regular square array (rows bonded to
// rows only through their vertical bonds, no Poisson coupling) this is exactly C22 = k_n.
//
// A rigid grip of disks reaches into the sample wherever a gripped disk sits off the grip's
// line, and constrains the sample's lateral contraction. The gauge stiffness leaves both
// out, as an extensometer does: the strain between two bands at a quarter and three
// quarters of the grip separation (the particles within one radius of each line),
//
//     eps_g = (mean u_y(band 2) - mean u_y(band 1)) / (mean y(band 2) - mean y(band 1)),
//     gauge = sigma / eps_g.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/world.h"

namespace granlab::dem {

struct UniaxialResult {
  double stiffness_Pa = 0;     // sigma / eps
  double reaction_N_m = 0;     // F_top per unit top displacement (N/m per m)
  double grip_height_m = 0;    // H
  double gauge_stiffness_Pa = 0;  // sigma over the strain between the quarter-height bands (0 if a band is empty)
  double gauge_length_m = 0;      // between the bands' mean heights, about H / 2
  double width_m = 0;          // W
  std::size_t n_bottom = 0, n_top = 0;
  bool ok = false;             // false: the network is singular (a loose cluster)
};

UniaxialResult uniaxial_stiffness(const World& w, const std::vector<std::int32_t>& bottom,
                                  const std::vector<std::int32_t>& top, double width_m);

// The top grip of an irregular (settled) sample: the highest particle of each of `bins`
// equal columns of [x0, x0 + width); empty columns are skipped. Excludes `exclude`.
std::vector<std::int32_t> top_layer(const Particles& p, double x0_m, double width_m, int bins,
                                    const std::vector<std::int32_t>& exclude = {});

// The grips of a sample driven at its base, as the wave laboratory's samples are tested
// statically (docs/physics.md section 7.6): the bottom grip is the first drive's group (along:
// the deposit's lowest disks; across: the turned sample's base).
struct Grips {
  std::vector<std::int32_t> bottom, top;
};
// Along: the top grip is the highest disk of each of as many equal columns across the sample's
// extent [min(x - r), + width_m) as the bottom grip has disks.
Grips along_grips(const World& w, double width_m);
// Across, on dem::turned_sample's world: the highest disk of each column 2 r wide across
// [0, box_width_m), as its base has one lowest disk per such column.
Grips across_grips(const World& turned);

}  // namespace granlab::dem
