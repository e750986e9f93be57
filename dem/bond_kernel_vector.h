// The bond law on vectors (Google Highway, dispatched at run time to the widest
// instruction set the processor has). Internal to dem: callers use add_bond_forces
// (dem/bond_kernel.h).
#pragma once
#include <cstddef>
#include <cstdint>

#include "dem/bond_force_scalar.h"

namespace granlab::dem::detail {

// The same bits as bond_records_range over slots [lo, hi) of a run: N bonds' law at once.
void bond_records_vector(const BondArrays& a, const RecordRun& run, std::size_t lo, std::size_t hi);

// Particles [lo, hi) as (x, y, phi, r) records at packed + 4 (p - lo) (RecordRun::packed).
void pack_particles_vector(const BondArrays& a, std::size_t lo, std::size_t hi, double* packed);

// The instruction set bond_force_range_vector runs on ("AVX3", "AVX2", "SSE4", "EMU128").
const char* bond_vector_target();

}  // namespace granlab::dem::detail
