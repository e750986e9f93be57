#include "continuum/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "dem/errors.h"

namespace granlab::continuum {

PlaneElasticity Law::material(Plane plane) const {
  if (C_Pa) return continuum::orthotropic((*C_Pa)[0], (*C_Pa)[1], (*C_Pa)[2], (*C_Pa)[3], rho_bulk_kg_m3);
  return isotropic(*E_Pa, *nu, rho_bulk_kg_m3, plane);
}

Law read_law(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the law file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  Law law;
  law.file = path;
  auto number = [&](const nlohmann::json& obj, const std::string& key, const std::string& where, bool required,
                    double lo, double hi, const char* allowed) -> std::optional<double> {
    if (!obj.contains(key) || obj[key].is_null()) {
      if (required) throw InputError(path + ": missing key '" + where + key + "' (" + allowed + ")");
      return std::nullopt;
    }
    if (!obj[key].is_number()) throw InputError(path + ": key '" + where + key + "' = " + obj[key].dump() + " must be a number (" + allowed + ")");
    const double v = obj[key].get<double>();
    if (!(v > lo && v < hi)) throw InputError(path + ": key '" + where + key + "' = " + obj[key].dump() + " out of range (" + allowed + ")");
    return v;
  };
  if (!j.is_object()) throw InputError(path + ": the law must be a JSON object");
  const double inf = INFINITY;
  law.rho_bulk_kg_m3 = *number(j, "rho_bulk_kg_m3", "", true, 0, inf, "> 0");
  law.K_Ic_Pa_sqrt_m = number(j, "K_Ic_Pa_sqrt_m", "", false, 0, inf, "> 0");
  law.a0_m = number(j, "a0_m", "", false, -inf, inf, "a number");
  if (j.contains("C_Pa")) {
    if (!j["C_Pa"].is_object()) throw InputError(path + ": key 'C_Pa' must be an object {C11, C22, C12, C66}");
    const auto& c = j["C_Pa"];
    law.C_Pa = Eigen::Vector4d(*number(c, "C11", "C_Pa.", true, 0, inf, "> 0"), *number(c, "C22", "C_Pa.", true, 0, inf, "> 0"),
                               *number(c, "C12", "C_Pa.", true, -inf, inf, "C12^2 < C11 C22"),
                               *number(c, "C66", "C_Pa.", true, 0, inf, "> 0"));
    if ((*law.C_Pa)[2] * (*law.C_Pa)[2] >= (*law.C_Pa)[0] * (*law.C_Pa)[1])
      throw InputError(path + ": key 'C_Pa.C12' makes C not positive definite (allowed: C12^2 < C11 C22)");
  } else {
    law.E_Pa = number(j, "E_Pa", "", true, 0, inf, "> 0; or give C_Pa {C11, C22, C12, C66}");
    law.nu = number(j, "nu", "", true, -1, 0.5, "-1 < nu < 0.5");
  }
  if (j.contains("convention")) {
    if (!j["convention"].is_string() || (j["convention"] != "plane_strain" && j["convention"] != "plane_stress"))
      throw InputError(path + ": key 'convention' = " + j["convention"].dump() + " (allowed: \"plane_strain\", \"plane_stress\")");
    law.convention = j["convention"];
  }
  return law;
}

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

// Typed access to one TOML table that remembers which keys were read, so that anything left
// over is reported as unknown.
class Table {
 public:
  Table(const std::string& file, const toml::table& root, const std::string& name) : file_(file), name_(name) {
    if (const toml::node* n = root.get(name)) {
      table_ = n->as_table();
      if (!table_) fail(name, n, "a table [" + name + "]");
    }
  }
  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key) const { return table_ && table_->get(key); }

  double number(const std::string& key, double fallback, double lo, double hi, const std::string& allowed) {
    const toml::node* n = take(key);
    if (!n) return fallback;
    std::optional<double> v = n->value<double>();
    if (!v || !(n->is_floating_point() || n->is_integer())) fail(key, n, "a number " + allowed);
    if (!(*v >= lo && *v <= hi)) fail(key, n, allowed);
    return *v;
  }
  int integer(const std::string& key, int fallback, int lo, int hi) {
    const toml::node* n = take(key);
    if (!n) return fallback;
    if (!n->is_integer()) fail(key, n, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    const auto v = *n->value<int64_t>();
    if (v < lo || v > hi) fail(key, n, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const toml::node* n = take(key);
    if (!n) return fallback;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    const auto v = n->value<std::string>();
    if (!v || !n->is_string() || std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) fail(key, n, "one of " + list);
    return *v;
  }
  std::vector<Eigen::Vector2d> points(const std::string& key) {
    const toml::node* n = take(key);
    std::vector<Eigen::Vector2d> out;
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, n, "an array of [x, y] pairs");
    for (const auto& p : *a) {
      const toml::array* xy = p.as_array();
      if (!xy || xy->size() != 2 || !(*xy)[0].value<double>() || !(*xy)[1].value<double>()) fail(key, n, "an array of [x, y] pairs");
      out.emplace_back(*(*xy)[0].value<double>(), *(*xy)[1].value<double>());
    }
    return out;
  }
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_)
      if (!read_.count(std::string(k.str())))
        throw InputError(file_ + ": unknown key '" + name_ + "." + std::string(k.str()) + "' in [" + name_ + "]");
  }
  [[noreturn]] void fail(const std::string& key, const toml::node* n, const std::string& allowed) const {
    std::ostringstream s;
    s << file_ << ": key '" << name_ << (key == name_ ? "" : "." + key) << "' = ";
    if (n) n->visit([&](auto&& v) { s << v; });
    else s << "(missing)";
    s << " (allowed: " << allowed << ")";
    throw InputError(s.str());
  }

 private:
  const toml::node* take(const std::string& key) {
    if (!table_) return nullptr;
    read_.insert(key);
    return table_->get(key);
  }
  std::string file_, name_;
  const toml::table* table_ = nullptr;
  std::set<std::string> read_;
};

void apply_override(const std::string& file, toml::table& root, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set '" + kv + "': expected key=value (e.g. time.dt_fraction=0.3)");
  const std::string path = kv.substr(0, eq), text = kv.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", text}};
  }
  toml::table* t = &root;
  std::string rest = path;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const std::string head = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    if (!t->get(head)) t->insert(head, toml::table{});
    t = t->get(head)->as_table();
    if (!t) throw InputError(file + ": --set '" + path + "': '" + head + "' is not a table");
  }
  t->insert_or_assign(rest, *parsed.get("v"));
}

}  // namespace

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ": malformed TOML at line " << e.source().begin.line << ": " << e.description();
    throw InputError(s.str());
  }
  for (const auto& kv : overrides) apply_override(path, root, kv);
  const std::set<std::string> tables{"geometry", "experiment", "drive", "regions", "time", "damping", "crack", "load"};
  for (const auto& [k, v] : root)
    if (!tables.count(std::string(k.str())))
      throw InputError(path + ": unknown table or key '" + std::string(k.str()) +
                       "' (allowed: geometry, experiment, drive, regions, time, damping, crack, load)");

  Scene s;
  s.file = path;
  const double inf = INFINITY;
  Table ex(path, root, "experiment");
  const std::string kind = ex.choice("kind", "", {"wave_p", "wave_s", "tension", "static_uniaxial"});
  if (kind.empty()) ex.fail("kind", nullptr, "\"wave_p\", \"wave_s\", \"tension\", \"static_uniaxial\"");
  s.experiment = kind == "wave_p" ? Experiment::kWaveP : kind == "wave_s" ? Experiment::kWaveS
               : kind == "tension" ? Experiment::kTension : Experiment::kStaticUniaxial;
  s.plane = ex.choice("plane", "strain", {"strain", "stress"}) == "strain" ? Plane::kStrain : Plane::kStress;
  ex.finish();

  Table g(path, root, "geometry");
  s.width_m = g.number("width_m", 0.0, 1e-9, inf, "> 0 m");
  s.height_m = g.number("height_m", 0.0, 1e-9, inf, "> 0 m");
  if (s.width_m <= 0) g.fail("width_m", nullptr, "> 0 m");
  s.top_outline_m = g.points("top_outline_m");
  if (s.top_outline_m.empty()) {
    if (s.height_m <= 0) g.fail("height_m", nullptr, "> 0 m, or give top_outline_m");
    s.top_outline_m = {{0.0, s.height_m}, {s.width_m, s.height_m}};
  } else {
    double mean = 0.0;
    for (const auto& p : s.top_outline_m) mean += p.y() / s.top_outline_m.size();
    if (s.height_m <= 0) s.height_m = mean;
  }
  if (g.has("element_size_m")) {
    const double h = g.number("element_size_m", 0.0, 1e-12, std::min(s.width_m, s.height_m), "0 < h <= min(width, height)");
    s.nx = std::max(1, static_cast<int>(std::lround(s.width_m / h)));
    s.ny = std::max(1, static_cast<int>(std::lround(s.height_m / h)));
    if (g.has("nx") || g.has("ny")) g.fail("element_size_m", nullptr, "either element_size_m or nx/ny, not both");
  } else {
    s.nx = g.integer("nx", 0, 1, 100000);
    s.ny = g.integer("ny", 0, 1, 100000);
    if (s.nx == 0 || s.ny == 0) g.fail("nx", nullptr, "nx and ny (integers >= 1), or element_size_m");
  }
  s.pattern = g.choice("pattern", "union_jack", {"union_jack", "crossed"}) == "crossed" ? Pattern::kCrossed : Pattern::kUnionJack;
  g.finish();

  const bool wave = s.experiment == Experiment::kWaveP || s.experiment == Experiment::kWaveS;
  Table d(path, root, "drive");
  s.drive_velocity_m_s = d.number("velocity_m_s", 10.0, 1e-12, 1e4, "0 < v <= 1e4 m/s");
  s.drive_duration_s = d.number("duration_s", wave ? -1.0 : 0.0, 0.0, inf, ">= 0 s");
  if (wave && s.drive_duration_s < 0) d.fail("duration_s", nullptr, ">= 0 s (required for wave tests)");
  s.lateral_rollers = d.choice("lateral", "free", {"free", "roller"}) == "roller";
  d.finish();

  Table r(path, root, "regions");
  s.region_count = r.integer("count", 6, 1, 1000);
  r.finish();

  Table t(path, root, "time");
  s.duration_s = t.number("duration_s", wave ? -1.0 : 0.0, 0.0, inf, "> 0 s");
  if (wave && !(s.duration_s > 0)) t.fail("duration_s", nullptr, "> 0 s (required for wave tests)");
  s.dt_fraction = t.number("dt_fraction", 0.5, 1e-6, 2.0, "0 < fraction <= 2 of the element-bound stable step");
  s.sample_every = t.integer("sample_every", 1, 1, 1000000);
  t.finish();

  Table dm(path, root, "damping");
  const std::string dk = dm.choice("kind", "none", {"none", "viscous", "local"});
  s.damping.kind = dk == "none" ? Damping::Kind::kNone : dk == "viscous" ? Damping::Kind::kViscous : Damping::Kind::kLocal;
  s.damping.coefficient = s.damping.kind == Damping::Kind::kLocal ? dm.number("coefficient", 0.0, 0.0, 0.99, "0 <= alpha < 1 (local)")
                                                                    : dm.number("coefficient", 0.0, 0.0, inf, ">= 0 1/s (viscous)");
  dm.finish();

  Table c(path, root, "crack");
  s.crack_half_length_m = c.number("half_length_m", 0.0, 0.0, 0.5 * s.width_m, "0 <= a < width/2 m");
  s.j_inner_elements = c.number("j_inner_elements", 2.0, 0.0, 1000.0, "0 <= inner ring radius in elements");
  s.j_outer_elements = c.number("j_outer_elements", 5.0, 0.5, 1000.0, "outer ring radius in elements, > inner");
  if (s.j_outer_elements <= s.j_inner_elements) c.fail("j_outer_elements", nullptr, "> j_inner_elements");
  s.point_stress_m = c.number("point_stress_m", 0.0, 0.0, 0.5 * s.width_m, "0 (off) <= distance ahead of the tip < width/2 m");
  c.finish();

  Table l(path, root, "load");
  s.grip = l.choice("kind", "grip", {"grip", "traction"}) == "grip";
  s.stress_Pa = l.number("stress_Pa", 1e6, 1e-12, inf, "> 0 Pa");
  l.finish();
  return s;
}

}  // namespace granlab::continuum
