// The field lists of dem/fields.h: every array of Particles and Bonds is in its list, and the
// walks built on them (reordering, trimming, resizing) move every array.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "dem/fields.h"
#include "dem/reorder.h"
#include "test_util.h"

using namespace granlab::dem;
using namespace granlab::dem::testing;

namespace {

template <class S, class Walk>
std::size_t count_fields(const S& s, Walk walk) {
  std::size_t n = 0;
  std::set<std::string> names;
  walk([&](const Field& f, const auto&) { ++n, names.insert(f.name); }, s);
  EXPECT_EQ(names.size(), n) << "a name is used twice";
  return n;
}

}  // namespace

// Both structs hold nothing but std::vector members (one pointer triple each in every
// standard library); a new array left out of its list changes the size and fails here.
TEST(Fields, EveryArrayOfTheStateIsListed) {
  const auto particles = [](auto&& f, auto&... p) { for_each_particle_field(f, p...); };
  const auto bonds = [](auto&& f, auto&... b) { for_each_bond_field(f, b...); };
  EXPECT_EQ(count_fields(Particles{}, particles) * sizeof(std::vector<double>), sizeof(Particles));
  EXPECT_EQ(count_fields(Bonds{}, bonds) * sizeof(std::vector<double>), sizeof(Bonds));
}

// Resizing reaches every array, and a new particle is in no group.
TEST(Fields, ResizeReachesEveryParticleArray) {
  Particles p;
  p.resize(5);
  for_each_particle_field([](const Field& f, const auto& v) { EXPECT_EQ(v.size(), 5u) << f.name; }, p);
  for (std::int32_t g : p.group) EXPECT_EQ(g, -1);
}

// A reordering moves every bond array with its bond: each array of bond k after the
// permutation is that of the bond it came from.
TEST(Fields, PermutingTheBondsMovesEveryArray) {
  World w = random_lattice(5);
  for (std::size_t k = 0; k < w.bonds.size(); ++k) w.bonds.broken[k] = k % 3 == 0;  // a pattern to follow
  const Bonds before = w.bonds;
  std::vector<std::int32_t> order(w.bonds.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::int32_t(order.size() - 1 - k);
  permute_bonds(w.bonds, order);
  for_each_bond_field([&](const Field& f, const auto& was, const auto& now) {
    ASSERT_EQ(now.size(), was.size()) << f.name;
    for (std::size_t k = 0; k < now.size(); ++k) EXPECT_EQ(now[k], was[std::size_t(order[k])]) << f.name << " " << k;
  }, before, w.bonds);
}
