// Deposition is the costly part of building a sample, and studies rebuild the same sample
// many times: the settled particles are kept in an HDF5 cache keyed by every generator
// parameter and the seed. GRANLAB_CACHE_DIR chooses the folder ("off" disables it); the
// default is $HOME/.cache/granlab. A cached sample is the deposit bit for bit.
#pragma once
#include "dem/sample_spec.h"
#include "dem/world.h"

namespace granlab::dem {

// Fills w.p as deposit_sample (dem/deposit.h) does, from the cache when it holds the sample;
// a sample deposited anew is written to the cache (an unwritable cache only costs time).
void deposit_cached(World& w, const DepositSpec& spec, double radius_m, double density_kg_m3);

}  // namespace granlab::dem
