#include "core/law.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "core/errors.h"
#include "core/input_file.h"
#include "core/output.h"

namespace granlab {

using nlohmann::json;

namespace {

// The scalar keys of a law, top level and under C_Pa, with their allowed ranges.
struct Key {
  const char* name;
  std::optional<Estimate> Law::*field;
  double min;
  bool min_open;
  double max;
  bool max_open;
  const char* allowed;
};
constexpr double kInf = HUGE_VAL;
const Key kTopKeys[] = {
    {"E_Pa", &Law::E_Pa, 0.0, true, kInf, false, "> 0"},
    {"nu", &Law::nu, -1.0, true, 0.5, true, "-1 < nu < 0.5"},
    {"rho_bulk_kg_m3", &Law::rho_bulk_kg_m3, 0.0, true, kInf, false, "> 0"},
    {"K_Ic_Pa_sqrt_m", &Law::K_Ic_Pa_sqrt_m, 0.0, true, kInf, false, "> 0"},
    {"a0_m", &Law::a0_m, -kInf, false, kInf, false, "a finite number"},
};
const Key kCKeys[] = {
    {"C11", &Law::C11_Pa, 0.0, true, kInf, false, "> 0"},
    {"C22", &Law::C22_Pa, 0.0, true, kInf, false, "> 0"},
    {"C12", &Law::C12_Pa, -kInf, false, kInf, false, "a finite number, C12^2 < C11 C22"},
    {"C66", &Law::C66_Pa, 0.0, true, kInf, false, "> 0"},
};
constexpr std::size_t kTopCount = sizeof kTopKeys / sizeof kTopKeys[0];
constexpr std::size_t kCCount = sizeof kCKeys / sizeof kCKeys[0];

std::string num(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

[[noreturn]] void bad(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(source + ": key '" + key + "': " + what);
}

double number(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_number()) bad(source, key, "'" + v.dump() + "' is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(source, key, v.dump() + " is not finite");
  return d;
}

void check_keys(const json& j, const std::vector<std::string>& allowed, const std::string& source,
                const std::string& prefix) {
  if (!j.is_object()) bad(source, prefix.empty() ? "(top level)" : prefix, "must be a JSON object");
  for (const auto& item : j.items()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || item.key() == a;
    if (ok) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    bad(source, prefix + item.key(), "unknown key; allowed here: " + list);
  }
}

// Reads the values and the standard errors of the keys in `keys` from `values` and `sigmas`.
template <std::size_t N>
void read_quantities(Law& law, const Key (&keys)[N], const json& values, const json* sigmas,
                     const std::string& source, const std::string& prefix) {
  for (const Key& k : keys) {
    if (!values.contains(k.name)) continue;
    const std::string name = prefix + k.name;
    const double v = number(values[k.name], source, name);
    if ((k.min_open ? !(v > k.min) : !(v >= k.min)) || (k.max_open ? !(v < k.max) : !(v <= k.max)))
      bad(source, name, num(v) + " is out of range; allowed: " + k.allowed);
    (law.*(k.field)) = Estimate{v, std::nullopt};
  }
  if (!sigmas) return;
  for (const auto& item : sigmas->items()) {
    if (item.key() == "C_Pa") continue;  // handled by the caller
    const std::string name = "sigma." + prefix + item.key();
    const Key* key = nullptr;
    for (const Key& k : keys)
      if (item.key() == k.name) key = &k;
    if (!key) continue;  // unknown keys were rejected by check_keys
    if (!(law.*(key->field)))
      bad(source, name, "a standard error for a quantity the law does not give");
    const double s = number(item.value(), source, name);
    if (!(s >= 0.0)) bad(source, name, num(s) + " is out of range; allowed: >= 0");
    (law.*(key->field))->sigma = s;
  }
}

std::vector<std::string> names_of(const Key* keys, std::size_t n) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(keys[i].name);
  return out;
}

// The lattice constants and their standard errors (C_Pa, sigma.C_Pa), and the stiffness's
// definiteness when C11, C22 and C12 are all given.
void read_lattice(Law& law, const json& j, const json* sigma, const std::string& source) {
  const std::vector<std::string> ck = names_of(kCKeys, kCCount);
  if (!j.contains("C_Pa")) {
    if (sigma && sigma->contains("C_Pa"))
      bad(source, "sigma.C_Pa", "standard errors for C_Pa, which the law does not give");
    return;
  }
  check_keys(j["C_Pa"], ck, source, "C_Pa.");
  const json* sC = nullptr;
  if (sigma && sigma->contains("C_Pa")) {
    check_keys((*sigma)["C_Pa"], ck, source, "sigma.C_Pa.");
    sC = &(*sigma)["C_Pa"];
  }
  read_quantities(law, kCKeys, j["C_Pa"], sC, source, "C_Pa.");
  if (law.C12_Pa && law.C11_Pa && law.C22_Pa &&
      !(law.C12_Pa->value * law.C12_Pa->value < law.C11_Pa->value * law.C22_Pa->value))
    bad(source, "C_Pa.C12", num(law.C12_Pa->value) +
                                " makes the stiffness indefinite; allowed: C12^2 < C11 C22");
  if (law.E_Pa || law.nu)
    bad(source, "C_Pa", "given together with E_Pa/nu; a law is isotropic or lattice, not both");
}

std::vector<std::string> strings(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_array()) bad(source, key, "must be an array of strings");
  std::vector<std::string> out;
  for (const auto& d : v) {
    if (!d.is_string()) bad(source, key, d.dump() + " is not a string");
    out.push_back(d.get<std::string>());
  }
  return out;
}

Provenance read_provenance(const json& p, const std::string& source) {
  check_keys(p, {"inputs", "granlab_version", "date_utc", "seeds", "fits", "note"}, source, "provenance.");
  auto str = [&](const json& v, const std::string& key) {
    if (!v.is_string()) bad(source, key, v.dump() + " is not a string");
    return v.get<std::string>();
  };
  Provenance out;
  if (p.contains("inputs")) {
    if (!p["inputs"].is_array()) bad(source, "provenance.inputs", "must be an array");
    for (const auto& in : p["inputs"]) {
      check_keys(in, {"path", "sha256", "kind"}, source, "provenance.inputs[].");
      InputRecord r;
      if (in.contains("path")) r.path = str(in["path"], "provenance.inputs[].path");
      if (in.contains("sha256")) r.sha256 = str(in["sha256"], "provenance.inputs[].sha256");
      if (in.contains("kind")) r.kind = str(in["kind"], "provenance.inputs[].kind");
      out.inputs.push_back(r);
    }
  }
  if (p.contains("granlab_version")) out.granlab_version = str(p["granlab_version"], "provenance.granlab_version");
  if (p.contains("date_utc")) out.date_utc = str(p["date_utc"], "provenance.date_utc");
  if (p.contains("seeds")) {
    if (!p["seeds"].is_array()) bad(source, "provenance.seeds", "must be an array of integers");
    for (const auto& s : p["seeds"]) {
      if (!s.is_number_integer()) bad(source, "provenance.seeds", s.dump() + " is not an integer");
      out.seeds.push_back(s.get<long long>());
    }
  }
  if (p.contains("fits")) {
    if (!p["fits"].is_object()) bad(source, "provenance.fits", "must be an object");
    out.fits = p["fits"];
  }
  if (p.contains("note")) out.note = str(p["note"], "provenance.note");
  return out;
}

}  // namespace

Law isotropic_law(double E_Pa, double nu, double rho_kg_m3) {
  Law law;
  law.E_Pa = Estimate{E_Pa, std::nullopt};
  law.nu = Estimate{nu, std::nullopt};
  law.rho_bulk_kg_m3 = Estimate{rho_kg_m3, std::nullopt};
  return law;
}

Law orthotropic_law(double C11_Pa, double C22_Pa, double C12_Pa, double C66_Pa, double rho_kg_m3) {
  Law law;
  law.C11_Pa = Estimate{C11_Pa, std::nullopt};
  law.C22_Pa = Estimate{C22_Pa, std::nullopt};
  law.C12_Pa = Estimate{C12_Pa, std::nullopt};
  law.C66_Pa = Estimate{C66_Pa, std::nullopt};
  law.rho_bulk_kg_m3 = Estimate{rho_kg_m3, std::nullopt};
  return law;
}

const std::vector<LawQuantity>& law_quantities() {
  static const std::vector<LawQuantity> all = [] {
    std::vector<LawQuantity> q;
    for (const Key& k : kTopKeys) q.push_back({k.name, k.field});
    for (const Key& k : kCKeys) q.push_back({std::string("C_Pa.") + k.name, k.field});
    return q;
  }();
  return all;
}

json law_to_json(const Law& law) {
  json j = json::object();
  json sigma = json::object();
  for (const Key& k : kTopKeys) {
    const auto& e = law.*(k.field);
    if (!e) continue;
    j[k.name] = e->value;
    if (e->sigma) sigma[k.name] = *e->sigma;
  }
  json C = json::object(), sC = json::object();
  for (const Key& k : kCKeys) {
    const auto& e = law.*(k.field);
    if (!e) continue;
    C[k.name] = e->value;
    if (e->sigma) sC[k.name] = *e->sigma;
  }
  if (!C.empty()) j["C_Pa"] = C;
  if (!sC.empty()) sigma["C_Pa"] = sC;
  j["sigma"] = sigma;
  j["convention"] = law.convention;
  j["diagnostics"] = law.diagnostics;
  json inputs = json::array();
  for (const auto& in : law.provenance.inputs)
    inputs.push_back({{"path", in.path}, {"sha256", in.sha256}, {"kind", in.kind}});
  j["provenance"] = {{"inputs", inputs},
                     {"granlab_version", law.provenance.granlab_version},
                     {"date_utc", law.provenance.date_utc},
                     {"seeds", law.provenance.seeds},
                     {"fits", law.provenance.fits}};
  if (!law.provenance.note.empty()) j["provenance"]["note"] = law.provenance.note;
  return j;
}

Law law_from_json(const json& j, const std::string& source) {
  std::vector<std::string> top = names_of(kTopKeys, kTopCount);
  for (const char* k : {"C_Pa", "sigma", "convention", "diagnostics", "provenance"}) top.push_back(k);
  check_keys(j, top, source, "");

  const json* sigma = nullptr;
  if (j.contains("sigma")) {
    std::vector<std::string> sk = names_of(kTopKeys, kTopCount);
    sk.push_back("C_Pa");
    check_keys(j["sigma"], sk, source, "sigma.");
    sigma = &j["sigma"];
  }
  Law law;
  read_quantities(law, kTopKeys, j, sigma, source, "");
  read_lattice(law, j, sigma, source);

  if (!j.contains("convention")) bad(source, "convention", "missing; allowed: \"plane_strain\"");
  if (!j["convention"].is_string() || j["convention"].get<std::string>() != "plane_strain")
    bad(source, "convention", j["convention"].dump() + " is not allowed; allowed: \"plane_strain\"");
  law.convention = "plane_strain";

  if (j.contains("diagnostics")) law.diagnostics = strings(j["diagnostics"], source, "diagnostics");
  if (j.contains("provenance")) law.provenance = read_provenance(j["provenance"], source);
  return law;
}

void write_law(const std::string& path, const Law& law) {
  output::write_text(path, law_to_json(law).dump(2) + "\n");
}

Law read_law(const std::string& path) {
  std::ifstream in = input::open_input(path, "law (JSON)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON at byte " + std::to_string(e.byte) + " (" + e.what() + ")");
  } catch (const json::out_of_range& e) {
    // A number beyond a double (2e655): the JSON parser reports it as out_of_range, not as a
    // parse_error, and its message names the number.
    throw InputError(path + ": a number is out of range (" + e.what() +
                     "); allowed: numbers of magnitude up to 1.7976931348623157e308");
  }
  return law_from_json(j, path);
}

}  // namespace granlab
