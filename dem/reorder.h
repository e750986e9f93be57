// Memory order of a large sample: particles along a Hilbert curve, bonds colour by colour.
//
// The bond kernel reads both particles of every bond and runs colour by colour
// (dem/bond_kernel.h). In the order a generator produces (rows of a lattice, the drop order
// of a deposit) the two ends of a bond can lie far apart in memory, and each colour pass
// gathers its bonds from all over the bond arrays. Reordering once, before the run:
//   1. particles sorted by the Hilbert index of their centre (a 2^16 x 2^16 grid over the
//      sample's bounding box): neighbours in space are near in memory, in every direction;
//   2. bonds renumbered to the new particle indices and sorted by the run's schedule
//      (particle block, colour, lower particle index; dem/bond_kernel.h): each colour pass
//      then streams its bonds contiguously and touches the particles in increasing order.
//      The greedy colouring of a sorted list is the same colouring, so the run's schedule
//      is the identity (BondSchedule::contiguous).
// The physics does not change, only the order of floating-point sums per particle.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/bond_kernel.h"
#include "dem/world.h"

namespace granlab::dem {

// The Hilbert index of cell (x, y) on a 2^order x 2^order grid.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int order = 16);

// perm[new] = old: the particles sorted along the Hilbert curve (ties by old index).
std::vector<std::int32_t> hilbert_order(const Particles& p);

// Reorders the bonds: bond k of the result is bond order[k] of the input (every array).
void permute_bonds(Bonds& b, const std::vector<std::int32_t>& order);

// Applies perm (perm[new] = old) to every particle array, the bonds' particle indices and
// the groups' member lists, then sorts the bonds by colour and lower particle index.
void reorder_world(World& w, const std::vector<std::int32_t>& perm);

// The default for scenes: Hilbert order from this many particles up, where the bond
// schedule cuts the sample into particle blocks (dem/bond_kernel.h), so that each block is
// a compact patch whose bonds are stored together. Below it the whole sample sits in cache
// and the generator's order costs little.
constexpr std::size_t kReorderFromParticles = kBlockFromParticles;

}  // namespace granlab::dem
