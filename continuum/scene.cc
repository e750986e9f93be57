#include "continuum/scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/format.h"
#include "core/size_limits.h"
#include "core/toml_input.h"

namespace granlab::continuum {

const char* to_string(Experiment e) {
  switch (e) {
    case Experiment::kWaveP: return "wave_p";
    case Experiment::kWaveS: return "wave_s";
    case Experiment::kTension: return "tension";
    case Experiment::kStaticUniaxial: return "static_uniaxial";
  }
  return "?";
}

namespace {

using input::TableReader;

Eigen::Vector2d point(const std::array<double, 2>& p) { return {p[0], p[1]}; }

// [geometry]: the block's width, its top (flat at height_m, or an outline), and its mesh
// (nx by ny, or square elements of element_size_m).
void read_geometry(TableReader& top, Scene& s) {
  const std::string& path = s.file;
  const double inf = INFINITY;
  TableReader g(path, top.table("geometry"), "geometry");
  s.width_m = g.real_described("width_m", 0.0, 1e-9, inf, "> 0 m");
  s.height_m = g.real_described("height_m", 0.0, 1e-9, inf, "> 0 m");
  if (s.width_m <= 0) g.fail("width_m", "missing; allowed: > 0 m");
  for (const auto& p : g.points("top_outline_m")) s.top_outline_m.push_back(point(p));
  if (!s.top_outline_m.empty() && g.has("height_m"))
    g.fail("height_m", "given together with top_outline_m; allowed: height_m (a flat top) or top_outline_m, not both");
  if (s.top_outline_m.empty()) {
    if (s.height_m <= 0) g.fail("height_m", "missing; allowed: > 0 m, or give top_outline_m");
    s.top_outline_m = {{0.0, s.height_m}, {s.width_m, s.height_m}};
  } else {
    double mean = 0.0;
    for (const auto& p : s.top_outline_m) mean += p.y() / s.top_outline_m.size();
    if (s.height_m <= 0) s.height_m = mean;
  }
  if (g.has("element_size_m")) {
    const double h = g.real_described("element_size_m", 0.0, 1e-12, std::min(s.width_m, s.height_m), "0 < h <= min(width, height)");
    s.nx = std::max(1, static_cast<int>(std::lround(s.width_m / h)));
    s.ny = std::max(1, static_cast<int>(std::lround(s.height_m / h)));
    if (g.has("nx") || g.has("ny")) g.fail("element_size_m", "give either element_size_m or nx/ny, not both");
  } else {
    s.nx = g.integer("nx", 0, 1, 100000);
    s.ny = g.integer("ny", 0, 1, 100000);
    if (s.nx == 0 || s.ny == 0) g.fail("nx", "missing; allowed: nx and ny (integers >= 1), or element_size_m");
  }
  s.pattern = g.choice("pattern", "union_jack", {"union_jack", "crossed"}) == "crossed" ? Pattern::kCrossed : Pattern::kUnionJack;
  g.finish();
}

// About 250 bytes per triangle (the element's geometry, its strain operator and stress, its
// share of the nodal arrays and the sparse stiffness), measured as peak memory over 200 x 200
// to 800 x 800 cells (docs/results.md, "Size estimates"), and a base for the program itself.
double mesh_bytes(const Scene& s) {
  const double triangles = double(s.nx) * double(s.ny) * (s.pattern == Pattern::kCrossed ? 4 : 2);
  return 20.0 * (1 << 20) + 250.0 * triangles;
}

}  // namespace

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  const toml::table root = input::read_toml_file(path, "continuum scene", overrides);
  TableReader top(path, &root, "");

  Scene s;
  s.file = path;
  const double inf = INFINITY;
  TableReader ex(path, top.table("experiment"), "experiment");
  const std::string kind = ex.choice("kind", "", {"wave_p", "wave_s", "tension", "static_uniaxial"});
  if (kind.empty()) ex.fail("kind", "missing; allowed: \"wave_p\", \"wave_s\", \"tension\", \"static_uniaxial\"");
  s.experiment = kind == "wave_p" ? Experiment::kWaveP : kind == "wave_s" ? Experiment::kWaveS
               : kind == "tension" ? Experiment::kTension : Experiment::kStaticUniaxial;
  s.plane = ex.choice("plane", "strain", {"strain", "stress"}) == "strain" ? Plane::kStrain : Plane::kStress;
  ex.finish();

  read_geometry(top, s);

  const bool wave = s.experiment == Experiment::kWaveP || s.experiment == Experiment::kWaveS;
  TableReader d(path, top.table("drive"), "drive");
  s.drive_velocity_m_s = d.real_described("velocity_m_s", 10.0, 1e-12, 1e4, "0 < v <= 1e4 m/s");
  s.drive_duration_s = d.real_described("duration_s", wave ? -1.0 : 0.0, 0.0, inf, ">= 0 s");
  if (wave && s.drive_duration_s < 0) d.fail("duration_s", "missing; allowed: >= 0 s (required for wave tests)");
  s.lateral_rollers = d.choice("lateral", "free", {"free", "roller"}) == "roller";
  d.finish();

  TableReader r(path, top.table("regions"), "regions");
  s.region_count = r.integer("count", 6, 1, 1000);
  r.finish();

  TableReader t(path, top.table("time"), "time");
  s.duration_s = t.real_described("duration_s", wave ? -1.0 : 0.0, 0.0, inf, "> 0 s");
  if (wave && !(s.duration_s > 0)) t.fail("duration_s", "missing; allowed: > 0 s (required for wave tests)");
  s.dt_fraction = t.real_described("dt_fraction", 0.5, 1e-6, 2.0, "0 < fraction <= 2 of the element-bound stable step");
  s.sample_every = t.integer("sample_every", 1, 1, 1000000);
  t.finish();

  TableReader dm(path, top.table("damping"), "damping");
  const std::string dk = dm.choice("kind", "none", {"none", "viscous", "local"});
  s.damping.kind = dk == "none" ? Damping::Kind::kNone : dk == "viscous" ? Damping::Kind::kViscous : Damping::Kind::kLocal;
  s.damping.coefficient = s.damping.kind == Damping::Kind::kLocal ? dm.real_described("coefficient", 0.0, 0.0, 0.99, "0 <= alpha < 1 (local)")
                                                                    : dm.real_described("coefficient", 0.0, 0.0, inf, ">= 0 1/s (viscous)");
  dm.finish();

  TableReader c(path, top.table("crack"), "crack");
  s.crack_half_length_m = c.real_described("half_length_m", 0.0, 0.0, 0.5 * s.width_m, "0 <= a < width/2 m");
  s.j_inner_elements = c.real_described("j_inner_elements", 2.0, 0.0, 1000.0, "0 <= inner ring radius in elements");
  s.j_outer_elements = c.real_described("j_outer_elements", 5.0, 0.5, 1000.0, "outer ring radius in elements, > inner");
  if (s.j_outer_elements <= s.j_inner_elements) c.fail("j_outer_elements", "value " + short_number(s.j_outer_elements) + " is not above j_inner_elements; allowed: > j_inner_elements");
  s.point_stress_m = c.real_described("point_stress_m", 0.0, 0.0, 0.5 * s.width_m, "0 (off) <= distance ahead of the tip < width/2 m");
  c.finish();

  TableReader l(path, top.table("load"), "load");
  s.grip = l.choice("kind", "grip", {"grip", "traction"}) == "grip";
  s.stress_Pa = l.real_described("stress_Pa", 1e6, 1e-12, inf, "> 0 Pa");
  l.finish();
  TableReader o(path, top.table("output"), "output");
  s.frame_every = o.integer("frame_every", 0, 0, 1000000000);
  o.finish();
  s.limits = read_limits(top);
  top.finish();
  check_memory(mesh_bytes(s), "a mesh of " + count_text(double(s.nx) * s.ny) + " cells, about " +
               memory_text(mesh_bytes(s)), s.limits, path, "coarsen the mesh (geometry.nx, geometry.ny)");
  return s;
}

std::string real_override(const std::string& key, double value) {
  std::string text = exact_number(value);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // a TOML float, not an integer
  return key + "=" + text;
}

std::string integer_override(const std::string& key, int value) { return key + "=" + std::to_string(value); }

}  // namespace granlab::continuum
