// The field lists of dem/fields.h written to and read from an HDF5 group: one dataset per
// array whose use has the given bit, named, with its unit and meaning. Flags (uint8 in
// memory) go out as int32 where a reader other than granlab's checkpoints opens the file, so
// that ParaView's XDMF and h5py see plain integers.
#pragma once
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/h5_util.h"
#include "dem/fields.h"

namespace granlab::dem {

enum class FlagType { AsStored, Int32 };

template <class F>
void for_each_field(const Particles& p, F&& f) { for_each_particle_field(f, p); }
template <class F>
void for_each_field(Particles& p, F&& f) { for_each_particle_field(f, p); }
template <class F>
void for_each_field(const Bonds& b, F&& f) { for_each_bond_field(f, b); }
template <class F>
void for_each_field(Bonds& b, F&& f) { for_each_bond_field(f, b); }

template <class S>
void write_fields(hid_t g, const S& s, unsigned use, FlagType flags = FlagType::Int32) {
  for_each_field(s, [&](const Field& f, const auto& v) {
    if (!(f.use & use)) return;
    using T = typename std::decay_t<decltype(v)>::value_type;
    if constexpr (std::is_same_v<T, std::uint8_t>) {
      if (flags == FlagType::Int32) {
        h5::write(g, f.name, std::vector<std::int32_t>(v.begin(), v.end()), {f.unit, f.meaning});
        return;
      }
    }
    h5::write(g, f.name, v, {f.unit, f.meaning});
  });
}

// Reads every array with the bit (h5::read throws where a dataset is absent).
template <class S>
void read_fields(hid_t g, S& s, unsigned use) {
  for_each_field(s, [&](const Field& f, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if (f.use & use) v = h5::read<T>(g, f.name);
  });
}

}  // namespace granlab::dem
