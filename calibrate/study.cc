#include "calibrate/study.h"
#include "calibrate/format.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "dem/errors.h"
#include "dem/scene.h"

namespace granlab::calibrate {

const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::kSbplx: return "SBPLX";
    case Algorithm::kBobyqa: return "BOBYQA";
    case Algorithm::kCobyla: return "COBYLA";
  }
  return "?";
}

const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::kCl: return "c_l";
    case Quantity::kCs: return "c_s";
    case Quantity::kNu: return "nu";
    case Quantity::kE: return "E";
    case Quantity::kNBonds: return "n_bonds";
    case Quantity::kPorosity: return "porosity";
    case Quantity::kPorosityBulk: return "porosity_bulk";
    case Quantity::kKIc: return "K_Ic";
  }
  return "?";
}

const Target* find_target(const Study& s, Quantity q) {
  for (const auto& t : s.targets)
    if (t.quantity == q) return &t;
  return nullptr;
}

bool has_convention(Quantity q) {
  return q == Quantity::kCl || q == Quantity::kCs || q == Quantity::kNu || q == Quantity::kE;
}

double FreeParameter::to_value(double u) const {
  if (u <= 0) return min;
  if (u >= 1) return max;
  if (log) return std::exp(std::log(min) + u * (std::log(max) - std::log(min)));
  return min + u * (max - min);
}

double FreeParameter::to_unit(double value) const {
  if (log) return (std::log(value) - std::log(min)) / (std::log(max) - std::log(min));
  return (value - min) / (max - min);
}

namespace {

// Reads one TOML table, naming "file: key 'prefix.key'" in every error, and rejects keys it
// was not asked about.
class Reader {
 public:
  Reader(std::string file, const toml::table& t, std::string prefix)
      : file_(std::move(file)), t_(t), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_ + ": key '" + full(key) + "': " + what);
  }

  bool has(const std::string& key) {
    seen_.insert(key);
    return t_.contains(key);
  }

  std::string string(const std::string& key, const std::string& def, bool required = false) {
    if (!has(key)) {
      if (required) fail(key, "missing (a string is required)");
      return def;
    }
    auto v = t_[key].value<std::string>();
    if (!v) fail(key, "expected a string");
    return *v;
  }

  double number(const std::string& key, double def, double lo, double hi, bool required = false) {
    if (!has(key)) {
      if (required) fail(key, "missing (a number in [" + exact_number(lo) + ", " + exact_number(hi) + "] is required)");
      return def;
    }
    const auto* node = t_.get(key);
    double v;
    if (auto d = node->value_exact<double>()) v = *d;
    else if (auto i = node->value_exact<int64_t>()) v = double(*i);
    else fail(key, "expected a number");
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(key, "value " + exact_number(v) + " is out of range; allowed: [" + exact_number(lo) + ", " + exact_number(hi) + "]");
    return v;
  }

  int integer(const std::string& key, int def, int lo, int hi) {
    if (!has(key)) return def;
    auto v = t_[key].value_exact<int64_t>();
    if (!v) fail(key, "expected an integer");
    if (*v < lo || *v > hi)
      fail(key, "value " + std::to_string(*v) + " is out of range; allowed: " + std::to_string(lo) + ".." +
                    std::to_string(hi));
    return int(*v);
  }

  bool boolean(const std::string& key, bool def) {
    if (!has(key)) return def;
    auto v = t_[key].value_exact<bool>();
    if (!v) fail(key, "expected true or false");
    return *v;
  }

  std::vector<std::string> strings(const std::string& key) {
    std::vector<std::string> out;
    if (!has(key)) return out;
    const auto* arr = t_[key].as_array();
    if (!arr) fail(key, "expected an array of strings \"key=value\"");
    for (const auto& e : *arr) {
      auto s = e.value<std::string>();
      if (!s) fail(key, "expected an array of strings \"key=value\"");
      out.push_back(*s);
    }
    return out;
  }

  std::vector<int> integers(const std::string& key, std::vector<int> def, int lo, int hi) {
    if (!has(key)) return def;
    const auto* arr = t_[key].as_array();
    if (!arr || arr->empty()) fail(key, "expected a non-empty array of integers");
    std::vector<int> out;
    for (const auto& e : *arr) {
      auto v = e.value_exact<int64_t>();
      if (!v) fail(key, "expected an array of integers");
      if (*v < lo || *v > hi)
        fail(key, "value " + std::to_string(*v) + " is out of range; allowed: " + std::to_string(lo) + ".." +
                      std::to_string(hi));
      out.push_back(int(*v));
    }
    return out;
  }

  const toml::table* table(const std::string& key) {
    if (!has(key)) return nullptr;
    const auto* t = t_[key].as_table();
    if (!t) fail(key, "expected a [" + key + "] table");
    return t;
  }

  const toml::array* array_of_tables(const std::string& key) {
    if (!has(key)) return nullptr;
    const auto* arr = t_[key].as_array();
    if (!arr || !arr->is_array_of_tables()) fail(key, "expected [[" + key + "]] tables");
    return arr;
  }

  void reject_unknown() const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (seen_.count(key)) continue;
      std::string list;
      for (const auto& s : seen_) list += (list.empty() ? "" : ", ") + s;
      throw InputError(file_ + ": unknown key '" + full(key) + "'; allowed here: " + list);
    }
  }

 private:
  std::string full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  std::string file_;
  const toml::table& t_;
  std::string prefix_;
  std::set<std::string> seen_;
};

template <typename E>
E choose(Reader& r, const std::string& key, const std::string& value,
         const std::vector<std::pair<std::string, E>>& options) {
  std::string allowed;
  for (const auto& [name, e] : options) {
    if (name == value) return e;
    allowed += (allowed.empty() ? "" : " | ") + name;
  }
  r.fail(key, "value '" + value + "' is not allowed; allowed: " + allowed);
}

FreeParameter read_parameter(Reader& r, const std::string& file) {
  FreeParameter p;
  p.key = r.string("key", "", true);
  if (p.key == "sample.deposit.seed")
    r.fail("key", "'sample.deposit.seed' cannot be free (it is an integer; use `packings` to average over seeds)");
  p.log = r.boolean("log", false);
  const double lo = p.log ? 1e-300 : -1e300;
  p.min = r.number("min", 0, lo, 1e300, true);
  p.max = r.number("max", 0, lo, 1e300, true);
  if (!(p.max > p.min)) r.fail("max", "value " + exact_number(p.max) + " must exceed min = " + exact_number(p.min));
  const double mid = p.log ? std::sqrt(p.min * p.max) : 0.5 * (p.min + p.max);
  p.start = r.number("start", mid, p.min, p.max);
  r.reject_unknown();
  (void)file;
  return p;
}

Target read_target(Reader& r) {
  Target t;
  t.quantity = choose<Quantity>(r, "quantity", r.string("quantity", "", true),
                                {{"c_l", Quantity::kCl}, {"c_s", Quantity::kCs}, {"nu", Quantity::kNu},
                                 {"E", Quantity::kE}, {"n_bonds", Quantity::kNBonds},
                                 {"porosity", Quantity::kPorosity}, {"porosity_bulk", Quantity::kPorosityBulk},
                                 {"K_Ic", Quantity::kKIc}});
  if (has_convention(t.quantity)) {
    t.paper_convention = choose<bool>(r, "convention", r.string("convention", "", true),
                                      {{"paper", true}, {"physical", false}});
  } else if (r.has("convention")) {
    r.fail("convention", std::string("'") + quantity_name(t.quantity) + "' has no convention (only c_l, c_s, nu, E)");
  }
  const double lo = t.quantity == Quantity::kNu ? -1 : 1e-300;
  t.value = r.number("value", 0, lo, 1e300, true);
  if (t.value == 0) r.fail("value", "must not be 0 (the objective is a relative error)");
  t.weight = r.number("weight", 1, 0, 1e12);
  t.tolerance = r.number("tolerance", -1, 0, 1);
  r.reject_unknown();
  return t;
}

// Loads the scene with every fixed override and each parameter at both bounds, so unknown
// keys and bounds the scene refuses fail now, named, and not after an hour of evaluations.
void check_against_scene(const Study& s) {
  auto context = [&](const std::string& what, const InputError& e) {
    return InputError(s.path + ": " + what + ": " + e.what());
  };
  try {
    dem::load_scene(s.scene, s.fixed);
  } catch (const InputError& e) {
    throw context("key 'fixed' (or 'scene')", e);
  }
  for (const auto& p : s.parameters) {
    for (double v : {p.min, p.max}) {
      std::vector<std::string> sets = s.fixed;
      sets.push_back(p.key + "=" + exact_number(v));
      try {
        dem::load_scene(s.scene, sets);
      } catch (const InputError& e) {
        throw context("parameter '" + p.key + "' at bound " + exact_number(v), e);
      }
    }
  }
}

}  // namespace

Study load_study(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << path << ":" << e.source().begin.line << ": " << e.description();
    if (!std::filesystem::exists(path)) msg.str(path + ": cannot open the study file (missing or unreadable)");
    throw InputError(msg.str());
  }
  Study s;
  s.path = path;
  Reader r(path, root, "");
  s.title = r.string("title", "");
  const std::string scene = r.string("scene", "", true);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  s.scene = std::filesystem::path(scene).is_absolute() ? scene : (dir / scene).lexically_normal().string();
  if (!std::filesystem::exists(s.scene)) r.fail("scene", "file '" + s.scene + "' does not exist");
  s.algorithm = choose<Algorithm>(r, "algorithm", r.string("algorithm", "SBPLX"),
                                  {{"SBPLX", Algorithm::kSbplx}, {"BOBYQA", Algorithm::kBobyqa},
                                   {"COBYLA", Algorithm::kCobyla}});
  s.max_evaluations = r.integer("max_evaluations", 200, 1, 1000000);
  s.packings = r.integer("packings", 1, 1, 1000);
  s.fixed = r.strings("fixed");
  s.stop_when_reached = r.boolean("stop_when_reached", true);
  s.initial_step = r.number("initial_step", 0.1, 1e-6, 1);
  s.predict_table1 = r.boolean("predict_table1", false);
  s.verify_seeds = r.integers("verify_seeds", {}, 1, 1000000000);
  s.validate_candidates = r.integer("validate_candidates", 0, 0, 1000);
  s.validation_seed_offset = r.integer("validation_seed_offset", 1000, s.packings, 1000000000 - 1000);
  s.validation_packings = r.integer("validation_packings", s.packings, s.packings, 1000);
  if (const toml::table* g = r.table("griffith")) {
    Reader gr(path, *g, "griffith");
    s.griffith.rows = gr.integer("rows", s.griffith.rows, 4, 10000);
    s.griffith.columns = gr.integer("columns", s.griffith.columns, 5, 10000);
    s.griffith.gap_m = gr.number("gap_m", s.griffith.gap_m, 0, 1);
    s.griffith.cracks = gr.integers("cracks", s.griffith.cracks, 1, 10000);
    gr.reject_unknown();
    for (int n : s.griffith.cracks)
      if (2 * n >= s.griffith.columns)
        gr.fail("cracks", "a crack of " + std::to_string(n) + " bonds is not below half the " +
                              std::to_string(s.griffith.columns) + " columns (the width correction needs 2a < W)");
    if (s.griffith.cracks.size() < 3)
      gr.fail("cracks", "at least 3 crack lengths are needed to fit K_Ic and a0");
  }
  for (const auto& f : s.fixed)
    if (f.rfind("sample.deposit.seed=", 0) == 0 && s.packings > 1)
      r.fail("fixed", "'" + f + "' conflicts with packings = " + std::to_string(s.packings) +
                          " (packings set the seeds 1..packings)");

  if (s.validate_candidates > 0) {
    const int v0 = s.validation_seed_offset + 1, v1 = s.validation_seed_offset + s.validation_packings;
    for (int seed : s.verify_seeds)
      if ((seed >= 1 && seed <= s.packings) || (seed >= v0 && seed <= v1))
        r.fail("verify_seeds", "value " + std::to_string(seed) + " is a " +
                                   (seed <= s.packings ? "training" : "validation") +
                                   " seed; allowed: seeds outside the training block 1.." +
                                   std::to_string(s.packings) + " and the validation block " + std::to_string(v0) +
                                   ".." + std::to_string(v1) + " (the verification must be independent)");
    for (const auto& f : s.fixed)
      if (f.rfind("sample.deposit.seed=", 0) == 0)
        r.fail("fixed", "'" + f + "' conflicts with validate_candidates = " +
                            std::to_string(s.validate_candidates) + " (the validation stage sets its own seeds)");
  }

  const toml::array* params = r.array_of_tables("parameter");
  if (!params || params->empty()) r.fail("parameter", "missing (at least one [[parameter]] table is required)");
  std::set<std::string> keys;
  for (std::size_t i = 0; i < params->size(); ++i) {
    Reader pr(path, *params->get(i)->as_table(), "parameter[" + std::to_string(i) + "]");
    s.parameters.push_back(read_parameter(pr, path));
    if (!keys.insert(s.parameters.back().key).second)
      pr.fail("key", "'" + s.parameters.back().key + "' is already a free parameter");
  }
  const toml::array* targets = r.array_of_tables("target");
  if (!targets || targets->empty()) r.fail("target", "missing (at least one [[target]] table is required)");
  for (std::size_t i = 0; i < targets->size(); ++i) {
    Reader tr(path, *targets->get(i)->as_table(), "target[" + std::to_string(i) + "]");
    s.targets.push_back(read_target(tr));
  }
  r.reject_unknown();
  if (find_target(s, Quantity::kKIc))
    for (const auto& p : s.parameters)
      if (p.key == "bond.K_Ic_Pa_sqrt_m")
        r.fail("parameter", "'bond.K_Ic_Pa_sqrt_m' cannot be free with a K_Ic target: the macroscopic K_Ic is "
                            "proportional to it, so it is derived (target / K_Ic per unit bond toughness)");
  if (s.algorithm == Algorithm::kBobyqa && s.parameters.size() < 2)
    r.fail("algorithm", "BOBYQA needs at least 2 free parameters; use SBPLX or COBYLA");
  check_against_scene(s);
  return s;
}

}  // namespace granlab::calibrate
