// A deposit cut down to its bulk (sample.deposit.trim, docs/physics.md section 1): which
// part of the settled, bonded packing the tests see.
//
//   none  the whole deposit (the default);
//   top   the disks whose centre lies above the bulk window's top (two diameters below the
//         highest top, dem/porosity.h) removed: the rough free surface goes, the walls, the
//         floor and the box stay;
//   bulk  the rough surface as for top, and the wall layers: only the disks whose centre lies
//         inside the bulk window's sides are kept. The floor layer stays: the along test
//         drives the lowest 20 disks (the scene's group), the floor row and a few disks of
//         the layer above; on a cut face they would be scattered over the cut's two or three
//         uneven layers and the drive would not be a plane source. So the bulk sample
//         differs from the top one by the walls alone, and across, where
//         the walls were base and top grip, base and grip are cut faces. The sample is
//         shifted so the window's sides are the box [0, width]: the centres lie in it and
//         the disks overhang its edges by up to a radius, as they straddle a porosity
//         window's, so the box holds the bulk's mass per unit width.
//
// Every bond touching a removed disk goes with it, and so does every disk left without a
// bond path to the largest bonded cluster (a loose cluster makes the static network
// singular and rattles in a wave test). The remaining bonds keep their bonding geometry, so
// the sample is at rest and unstressed. The cut is made after the deposit cache
// (dem/scene/deposit_cache.h), which holds the untrimmed settled disks only.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "dem/sample_spec.h"
#include "dem/world.h"

namespace granlab::dem {

struct TrimReport {
  std::size_t outside = 0;   // disks removed by the window
  std::size_t loose = 0;     // disks removed for having no bond path to the largest cluster
  std::size_t bonds = 0;     // bonds removed with them
};

// Cuts a deposit in the box [0, box_width_m] x [0, ...] (bonded, before groups are chosen)
// as `mode` says ("none", "top" or "bulk"), and sets its packing measures again.
// std::invalid_argument for another mode.
TrimReport trim_deposit(World& w, Trim mode);

// Keeps the particles with keep[k] != 0 (in their order) and the bonds between two kept
// particles, renumbered; returns the number of bonds removed. Groups must not be chosen yet.
std::size_t keep_particles(World& w, const std::vector<char>& keep);

// 1 for the particles of the largest cluster joined by intact bonds (the lowest index wins a
// tie), 0 for the rest.
std::vector<char> largest_bonded_cluster(const World& w);

}  // namespace granlab::dem
