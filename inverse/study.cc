#include "inverse/study.h"
#include "core/format.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/toml_input.h"
#include "dem/scene/scene.h"

namespace granlab::inverse {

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

using input::TableReader;

std::string required_string(TableReader& r, const std::string& key) {
  if (!r.has(key)) r.fail(key, "missing (a string is required)");
  return r.string(key, "");
}

double required_real(TableReader& r, const std::string& key, double lo, double hi) {
  if (!r.has(key)) r.fail(key, "missing (a number in [" + short_number(lo) + ", " + short_number(hi) + "] is required)");
  return r.real(key, 0, lo, hi);
}

std::vector<int> ints(const std::vector<int64_t>& v) { return std::vector<int>(v.begin(), v.end()); }

template <typename E>
E choose(TableReader& r, const std::string& key, const std::string& value,
         const std::vector<std::pair<std::string, E>>& options) {
  std::string allowed;
  for (const auto& [name, e] : options) {
    if (name == value) return e;
    allowed += (allowed.empty() ? "" : " | ") + name;
  }
  r.fail(key, "value '" + value + "' is not allowed; allowed: " + allowed);
}

FreeParameter read_parameter(TableReader& r, const std::string& file) {
  FreeParameter p;
  p.key = required_string(r, "key");
  if (p.key == "sample.deposit.seed")
    r.fail("key", "'sample.deposit.seed' cannot be free (it is an integer; use `packings` to average over seeds)");
  p.log = r.boolean("log", false);
  const double lo = p.log ? 1e-300 : -1e300;
  p.min = required_real(r, "min", lo, 1e300);
  p.max = required_real(r, "max", lo, 1e300);
  if (!(p.max > p.min)) r.fail("max", "value " + exact_number(p.max) + " must exceed min = " + exact_number(p.min));
  // The geometric midpoint as sqrt(min) sqrt(max): sqrt(min * max) over- or underflows for
  // bounds the ranges above allow (1e-300 and 1e-100 give 0, outside the bounds; 1e10 and
  // 1e300 give inf). Clamped, since rounding may step past bounds one ulp apart.
  const double mid = p.log ? std::clamp(std::sqrt(p.min) * std::sqrt(p.max), p.min, p.max)
                           : 0.5 * (p.min + p.max);
  p.start = r.real("start", mid, p.min, p.max);
  r.finish();
  (void)file;
  return p;
}

// What start = "network_model" needs (inverse/network_start.h): the model's speeds scale as
// sqrt(E_b), so E_b is placed from the speeds' level and one other parameter from their ratio.
void check_network_start(TableReader& r, const Study& s) {
  int others = 0;
  bool modulus = false;
  for (const auto& p : s.parameters) {
    if (p.key == "bond.E_Pa") modulus = true;
    else ++others;
  }
  if (!modulus || others > 1)
    r.fail("start", "'network_model' needs the free parameter bond.E_Pa and at most one other (this study frees " +
                        std::to_string(s.parameters.size()) + ")");
  const auto convention_of = [&](Quantity a, Quantity b) {
    const Target* ta = find_target(s, a);
    const Target* tb = find_target(s, b);
    return ta && tb && ta->paper_convention == tb->paper_convention;
  };
  if (!convention_of(Quantity::kCl, Quantity::kCs) && !convention_of(Quantity::kE, Quantity::kNu))
    r.fail("start", "'network_model' needs targets c_l and c_s, or E and nu, each pair in one convention");
}

Target read_target(TableReader& r) {
  Target t;
  t.quantity = choose<Quantity>(r, "quantity", required_string(r, "quantity"),
                                {{"c_l", Quantity::kCl}, {"c_s", Quantity::kCs}, {"nu", Quantity::kNu},
                                 {"E", Quantity::kE}, {"n_bonds", Quantity::kNBonds},
                                 {"porosity", Quantity::kPorosity}, {"porosity_bulk", Quantity::kPorosityBulk},
                                 {"K_Ic", Quantity::kKIc}});
  if (has_convention(t.quantity)) {
    t.paper_convention = choose<bool>(r, "convention", required_string(r, "convention"),
                                      {{"paper", true}, {"physical", false}});
  } else if (r.has("convention")) {
    r.fail("convention", std::string("'") + quantity_name(t.quantity) + "' has no convention (only c_l, c_s, nu, E)");
  }
  const double lo = t.quantity == Quantity::kNu ? -1 : 1e-300;
  t.value = required_real(r, "value", lo, 1e300);
  if (t.value == 0) r.fail("value", "must not be 0 (the objective is a relative error)");
  t.weight = r.real("weight", 1, 0, 1e12);
  t.tolerance = r.real("tolerance", -1, 0, 1);
  r.finish();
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

// The [griffith] table: the Griffith laboratory behind a K_Ic target.
void read_griffith(TableReader& gr, GriffithLabSettings& g) {
  g.rows = gr.integer("rows", g.rows, 4, 10000);
  g.columns = gr.integer("columns", g.columns, 5, 10000);
  g.gap_m = gr.real("gap_m", g.gap_m, 0, 1);
  g.cracks = ints(gr.integers("cracks", {g.cracks.begin(), g.cracks.end()}, 1, 10000));
  gr.finish();
  for (int n : g.cracks)
    if (2 * n >= g.columns)
      gr.fail("cracks", "a crack of " + std::to_string(n) + " bonds is not below half the " +
                            std::to_string(g.columns) + " columns (the width correction needs 2a < W)");
  if (g.cracks.size() < 3)
    gr.fail("cracks", "at least 3 crack lengths are needed to fit K_Ic and a0");
}

// The seed blocks: a fixed deposition seed conflicts with more than one packing and with the
// validation stage, and the verification seeds must lie outside the training and validation
// blocks.
void check_seed_blocks(TableReader& r, const Study& s) {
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
}

}  // namespace

Study load_study(const std::string& path) {
  const toml::table root = input::read_toml_file(path, "study");
  Study s;
  s.path = path;
  TableReader r(path, &root, "");
  s.title = r.string("title", "");
  const std::string scene = required_string(r, "scene");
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
  s.initial_step = r.real("initial_step", 0.1, 1e-6, 1);
  s.predict_table1 = r.boolean("predict_table1", false);
  s.network_model_start = choose<bool>(r, "start", r.string("start", "given"),
                                       {{"given", false}, {"network_model", true}});
  s.verify_seeds = ints(r.integers("verify_seeds", {}, 1, 1000000000));
  s.validate_candidates = r.integer("validate_candidates", 0, 0, 1000);
  s.validation_seed_offset = r.integer("validation_seed_offset", 1000, s.packings, 1000000000 - 1000);
  s.validation_packings = r.integer("validation_packings", s.packings, s.packings, 1000);
  if (const toml::table* g = r.table("griffith")) {
    TableReader gr(path, g, "griffith");
    read_griffith(gr, s.griffith);
  }
  check_seed_blocks(r, s);

  const toml::array* params = r.array_of_tables("parameter");
  if (!params || params->empty()) r.fail("parameter", "missing (at least one [[parameter]] table is required)");
  std::set<std::string> keys;
  for (std::size_t i = 0; i < params->size(); ++i) {
    TableReader pr(path, params->get(i)->as_table(), "parameter[" + std::to_string(i) + "]");
    s.parameters.push_back(read_parameter(pr, path));
    if (!keys.insert(s.parameters.back().key).second)
      pr.fail("key", "'" + s.parameters.back().key + "' is already a free parameter");
  }
  const toml::array* targets = r.array_of_tables("target");
  if (!targets || targets->empty()) r.fail("target", "missing (at least one [[target]] table is required)");
  for (std::size_t i = 0; i < targets->size(); ++i) {
    TableReader tr(path, targets->get(i)->as_table(), "target[" + std::to_string(i) + "]");
    s.targets.push_back(read_target(tr));
  }
  r.finish();
  if (find_target(s, Quantity::kKIc))
    for (const auto& p : s.parameters)
      if (p.key == "bond.K_Ic_Pa_sqrt_m")
        r.fail("parameter", "'bond.K_Ic_Pa_sqrt_m' cannot be free with a K_Ic target: the macroscopic K_Ic is "
                            "proportional to it, so it is derived (target / K_Ic per unit bond toughness)");
  if (s.network_model_start) check_network_start(r, s);
  if (s.algorithm == Algorithm::kBobyqa && s.parameters.size() < 2)
    r.fail("algorithm", "BOBYQA needs at least 2 free parameters; use SBPLX or COBYLA");
  check_against_scene(s);
  return s;
}

}  // namespace granlab::inverse
