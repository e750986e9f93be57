// Building a scene's sample: the particles (a regular lattice, or a deposit read from its
// cache or settled anew), their bonds, the bonds the scene severs, the memory order, and the
// particle groups chosen by position.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "dem/sample_spec.h"
#include "dem/scene/scene_file.h"
#include "dem/world.h"

namespace granlab::dem {

// Builds a regular lattice of equal disks with the given surface gap, lowest row at y = R.
void build_lattice(World& w, const LatticeSpec& spec, double radius_m, double density_kg_m3);

// The scene's particles and bonds with the scene's bond material, its severed pairs, its
// packing measures and its memory order (dem/reorder.h). Groups are not chosen yet.
void build_sample(World& w, const Scene& scene);

// The particles of one group spec, in index order; InputError (naming `file`) when the
// spec cannot be met.
std::vector<std::int32_t> select_group(const World& w, const GroupSpec& group, const std::string& file);

// Chooses every group of the scene, in the scene's order, and marks its particles.
void add_groups(World& w, const Scene& scene);

}  // namespace granlab::dem
