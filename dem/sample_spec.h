// What a scene asks of its sample, as plain data: a lattice or a deposit, the named
// particle groups and their drives. Read by the scene parser (dem/scene/scene_file.h), used by
// the sample builders (dem/scene/sample.h, dem/deposit.h); neither needs the other.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace granlab::dem {

enum class LatticeKind { kSquare, kHexagonal };
inline constexpr const char* kLatticeKindNames[] = {"square", "hexagonal"};

struct LatticeSpec {
  LatticeKind kind = LatticeKind::kSquare;
  int rows = 0, columns = 0;
  double gap_m = 0;             // surface gap between nearest neighbours
};

// The part of the bonded deposit kept (dem/trim.h).
enum class Trim { kNone, kTop, kBulk };
inline constexpr const char* kTrimNames[] = {"none", "top", "bulk"};

// Gravity deposition of disks into a box, then bonding (dem/deposit.h).
struct DepositSpec {
  int count = 0;
  double width_m = 0;
  double radius_spread = 0;     // radii uniform in R (1 +- spread)
  std::uint64_t seed = 1;
  double inflate_m = 0;         // contact radius = R + inflate/2: no two disks come closer
  double friction = 0.3;
  double settle_time_s = 0;     // 0: chosen from the drop height
  Trim trim = Trim::kNone;
};

// How a group picks its particles: the `count` lowest or highest, the bottom or top row, those
// inside `box_m`, or all.
enum class Select { kLowest, kHighest, kBottomRow, kTopRow, kBox, kAll };
inline constexpr const char* kSelectNames[] = {"lowest", "highest", "bottom_row", "top_row", "box", "all"};

struct GroupSpec {
  std::string name;
  Select select = Select::kAll;
  int count = 0;
  std::array<double, 4> box_m{};  // x0, y0, x1, y1
};

struct DriveSpec {
  std::string group;
  double vx_m_s = 0, vy_m_s = 0;
  double until_s = -1;          // < 0: for the whole run
};

}  // namespace granlab::dem
