// The coloured bond forces on vectors (Google Highway, dispatched at run time to the widest
// instruction set the processor has). Internal to dem: callers use add_bond_forces
// (dem/bond_kernel.h).
#pragma once
#include <cstddef>
#include <cstdint>

#include "dem/bond_force_scalar.h"

namespace granlab::dem::detail {

// The same bits as bond_force_range over order[lo..hi) (or lo..hi): N bonds' law at once,
// their forces added bond by bond in order. Callers pass one colour's bonds (or a thread's
// chunk of them), as add_bond_forces does.
void bond_force_range_vector(const BondArrays& a, const std::uint32_t* order, std::ptrdiff_t lo, std::ptrdiff_t hi);

// The instruction set bond_force_range_vector runs on ("AVX3", "AVX2", "SSE4", "EMU128").
const char* bond_vector_target();

}  // namespace granlab::dem::detail
