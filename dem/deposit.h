// Gravity deposition of disks into a box (paper: 270 disks settled under gravity, then
// bonded). No two disks may touch in the bonded sample, so the deposition runs on an
// inflated contact radius R + inflate/2: settled neighbours rest at a surface gap of about
// `inflate` (less the small contact overlap, which is checked), and the bonding threshold
// then decides which of those pairs are bonded.
#pragma once
#include "dem/sample_spec.h"
#include "dem/world.h"

namespace granlab::dem {

struct DepositReport {
  double height_m = 0;       // top of the highest disk
  double porosity = 0;       // 2D: 1 - disk area / (width x height)
  double min_gap_m = 0;      // smallest surface gap between any two disks (must be > 0)
  double settle_time_s = 0;
  std::size_t steps = 0;
};

// Fills w.p with the settled sample (rotations and velocities reset to zero). Seeded and
// reproducible bit for bit: the same spec gives the same sample.
DepositReport deposit_sample(World& w, const DepositSpec& spec, double radius_m, double density_kg_m3);

// Porosity and height of a sample in a box of the given width (2D, area based).
void measure_packing(const Particles& p, double width_m, double& height_m, double& porosity);

}  // namespace granlab::dem
