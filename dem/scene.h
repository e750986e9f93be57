// A scene is plain data read from a TOML file under data/scenes/, validated once: every
// key is known, every value has the right type and lies in its range, or InputError names
// the file, the key, the value and what is allowed. `--set key=value` overrides apply to the
// parsed file before validation, so they are checked the same way.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/simulation.h"
#include "dem/stable_step.h"
#include "dem/world.h"

namespace granlab::dem {

struct LatticeSpec {
  std::string kind = "square";  // square | hexagonal
  int rows = 0, columns = 0;
  double gap_m = 0;             // surface gap between nearest neighbours
};

// Gravity deposition of disks into a box, then bonding (dem/deposit.h).
struct DepositSpec {
  int count = 0;
  double width_m = 0;
  double radius_spread = 0;     // radii uniform in R (1 +- spread)
  std::uint64_t seed = 1;
  double inflate_m = 0;         // contact radius = R + inflate/2: no two disks come closer
  double friction = 0.3;
  double settle_time_s = 0;     // 0: chosen from the drop height
};

struct GroupSpec {
  std::string name;
  std::string select;           // lowest | highest | bottom_row | top_row | box | all
  int count = 0;
  std::array<double, 4> box_m{};  // x0, y0, x1, y1
};

struct DriveSpec {
  std::string group;
  double vx_m_s = 0, vy_m_s = 0;
  double until_s = -1;          // < 0: for the whole run
};

struct Scene {
  std::string path;
  std::string title;
  std::string source = "lattice";  // lattice | deposit
  std::string reorder = "auto";    // auto | hilbert | none (dem/reorder.h)
  double radius_m = 1e-3;
  double density_kg_m3 = 2650;
  LatticeSpec lattice;
  DepositSpec deposit;
  BondMaterial bond;
  double bonding_gap_m = 0.25e-3;
  std::vector<std::array<int, 2>> sever;  // bonds severed before the run, by particle pair
  // time
  double dt_fraction = 0.5;
  double duration_s = 0;
  std::size_t steps = 0;
  std::size_t sample_every = 1;
  // options, off unless asked for
  bool gravity = false;
  std::array<double, 2> g_m_s2{0, -9.81};
  double local_damping = 0;
  bool contacts = false;
  ContactParams contact;
  bool crack_growth = false;
  // boundary conditions and probes
  std::vector<GroupSpec> groups;
  std::vector<DriveSpec> drives;
  int regions = 0;
  std::string region_component = "y";
  std::string reaction_group;
  // initial velocities (verification scenes)
  double random_velocity_m_s = 0;
  double random_spin_rad_s = 0;
  std::uint64_t initial_seed = 1;
};

// Parses and validates; `sets` are "dotted.key=value" overrides.
Scene load_scene(const std::string& path, const std::vector<std::string>& sets = {});

// The sample, its bonds, groups and drives, and the initial velocities.
World build_world(const Scene& scene);

// The run's step, length and probes. The step is scene.dt_fraction of the stable step.
RunOptions build_run_options(const Scene& scene, const World& w, const StableStep& stable);

// Builds a regular lattice of equal disks with the given surface gap, lowest row at y = R.
void build_lattice(World& w, const LatticeSpec& spec, double radius_m, double density_kg_m3);

// Regions: `count` equal horizontal bands over the free particles, bottom to top.
RegionProbe horizontal_regions(const World& w, int count, int component);

}  // namespace granlab::dem
