#include "calibrate/law.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "calibrate/sha256.h"
#include "core/errors.h"

#ifndef GRANLAB_VERSION
#define GRANLAB_VERSION "unknown"
#endif

namespace granlab::calibrate {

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

std::string num(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

json estimate_json(const std::optional<Estimate>& e) {
  if (!e) return nullptr;
  json j = {{"value", e->value}};
  if (e->sigma) j["sigma"] = *e->sigma;
  return j;
}

json summary_json(const FitSummary& s) {
  json j = {{"converged", s.converged},   {"iterations", s.iterations},
            {"n_residuals", s.n_residuals}, {"n_parameters", s.n_parameters},
            {"rank", s.rank},             {"chi2", s.chi2},
            {"sigma_basis", s.sigma_basis}, {"diagnostics", s.diagnostics}};
  if (s.reduced_chi2) j["reduced_chi2"] = *s.reduced_chi2;
  return j;
}

void put(json& j, const char* key, const std::optional<Estimate>& e) {
  if (e) j[key] = estimate_json(e);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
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

}  // namespace

Provenance make_provenance(const std::string& input_path, const std::string& kind,
                           const std::vector<long long>& seeds) {
  Provenance p;
  p.inputs.push_back({input_path, sha256_file(input_path), kind});
  p.granlab_version = GRANLAB_VERSION;
  p.date_utc = utc_now();
  p.seeds = seeds;
  return p;
}

json fit_to_json(const ElasticFit& f) {
  json j = {{"n_rows", f.n_rows}, {"weights", f.weights}, {"summary", summary_json(f.summary)},
            {"model", "isotropic plane strain: c_s^2 = (E/rho)/(2(1+nu)), "
                      "c_l^2 = c_s^2 2(1-nu)/(1-2nu); physical speeds"}};
  put(j, "nu", f.nu);
  put(j, "E_over_rho_m2_s2", f.E_over_rho_m2_s2);
  put(j, "E_Pa", f.E_Pa);
  put(j, "rho_bulk_kg_m3", f.rho_bulk_kg_m3);
  put(j, "c_l_m_s", f.c_l_m_s);
  put(j, "c_s_m_s", f.c_s_m_s);
  if (f.speed_correlation) j["speed_correlation"] = *f.speed_correlation;
  return j;
}

json fit_to_json(const LatticeFit& f) {
  json j = {{"n_rows", f.n_rows}, {"n_static_tests", f.n_static_tests},
            {"summary", summary_json(f.summary)}};
  put(j, "C11_Pa", f.C11_Pa);
  put(j, "C22_Pa", f.C22_Pa);
  put(j, "C12_Pa", f.C12_Pa);
  put(j, "C66_Pa", f.C66_Pa);
  put(j, "rho_bulk_kg_m3", f.rho_bulk_kg_m3);
  return j;
}

json fit_to_json(const GriffithFit& f) {
  auto model = [](const StrengthLawFit& m) {
    json j = {{"n_points", m.n_points}, {"summary", summary_json(m.summary)}};
    put(j, "K_Ic_Pa_sqrt_m", m.K_Ic_Pa_sqrt_m);
    put(j, "A_Pa_m_m", m.A);
    put(j, "m", m.m);
    put(j, "a0_m", m.a0_m);
    put(j, "C_Pa", m.C_Pa);
    put(j, "r_m", m.r_m);
    if (m.rms_log_residual) j["rms_log_residual"] = *m.rms_log_residual;
    return j;
  };
  json j = {{"n_rows", f.n_rows},
            {"finite_width", f.finite_width},
            {"residuals", "log strength (relative misfit), unit weights"},
            {"models",
             {{"griffith", model(f.griffith)},
              {"griffith_pure", model(f.griffith_pure)},
              {"power", model(f.power)},
              {"power_a0", model(f.power_a0)},
              {"point_stress", model(f.point_stress)}}},
            {"diagnostics", f.diagnostics}};
  if (f.regime)
    j["griffith_regime"] = {{"min_half_length_m", f.regime->min_half_length_m},
                            {"K_Ic_Pa_sqrt_m", f.regime->K_Ic_Pa_sqrt_m},
                            {"n_points", f.regime->n_points},
                            {"max_relative_error", f.regime->max_relative_error},
                            {"rule", "pure Griffith, K_Ic refitted on a >= min_half_length_m"}};
  return j;
}

Law law_from_fit(const ElasticFit& fit, Provenance provenance) {
  Law law;
  law.E_Pa = fit.E_Pa;
  law.nu = fit.nu;
  law.rho_bulk_kg_m3 = fit.rho_bulk_kg_m3;
  law.diagnostics = fit.summary.diagnostics;
  law.provenance = std::move(provenance);
  law.provenance.fits["elastic"] = fit_to_json(fit);
  return law;
}

Law law_from_fit(const LatticeFit& fit, Provenance provenance) {
  Law law;
  law.C11_Pa = fit.C11_Pa;
  law.C22_Pa = fit.C22_Pa;
  law.C12_Pa = fit.C12_Pa;
  law.C66_Pa = fit.C66_Pa;
  law.rho_bulk_kg_m3 = fit.rho_bulk_kg_m3;
  law.diagnostics = fit.summary.diagnostics;
  law.provenance = std::move(provenance);
  law.provenance.fits["lattice"] = fit_to_json(fit);
  return law;
}

Law law_from_fit(const GriffithFit& fit, Provenance provenance) {
  Law law;
  law.K_Ic_Pa_sqrt_m = fit.griffith.K_Ic_Pa_sqrt_m;
  law.a0_m = fit.griffith.a0_m;
  law.diagnostics = fit.diagnostics;
  law.diagnostics.insert(law.diagnostics.end(), fit.griffith.summary.diagnostics.begin(),
                         fit.griffith.summary.diagnostics.end());
  law.provenance = std::move(provenance);
  law.provenance.fits["griffith"] = fit_to_json(fit);
  return law;
}

Law merge_laws(const std::vector<Law>& laws, const std::vector<std::string>& names) {
  Law out;
  out.provenance.granlab_version = GRANLAB_VERSION;
  out.provenance.date_utc = utc_now();
  std::vector<std::string> owner(sizeof kTopKeys / sizeof kTopKeys[0] + 4);
  for (std::size_t i = 0; i < laws.size(); ++i) {
    const Law& l = laws[i];
    if (l.convention != out.convention)
      throw InputError(names[i] + ": key 'convention': '" + l.convention + "'; allowed: plane_strain");
    std::size_t slot = 0;
    auto merge_key = [&](const char* key, std::optional<Estimate> Law::*field) {
      if (l.*field) {
        if (out.*field)
          throw InputError(names[i] + ": key '" + key + "' is also given by " + owner[slot] +
                           "; a merged law takes each quantity from one law");
        out.*field = l.*field;
        owner[slot] = names[i];
      }
      ++slot;
    };
    for (const Key& k : kTopKeys) merge_key(k.name, k.field);
    for (const Key& k : kCKeys) merge_key((std::string("C_Pa.") + k.name).c_str(), k.field);
    out.diagnostics.insert(out.diagnostics.end(), l.diagnostics.begin(), l.diagnostics.end());
    auto& p = out.provenance;
    p.inputs.insert(p.inputs.end(), l.provenance.inputs.begin(), l.provenance.inputs.end());
    p.seeds.insert(p.seeds.end(), l.provenance.seeds.begin(), l.provenance.seeds.end());
    for (const auto& item : l.provenance.fits.items()) {
      if (p.fits.contains(item.key()))
        throw InputError(names[i] + ": key 'provenance.fits." + item.key() +
                         "' is also given by another law");
      p.fits[item.key()] = item.value();
    }
  }
  if ((out.E_Pa || out.nu) && (out.C11_Pa || out.C22_Pa || out.C12_Pa || out.C66_Pa))
    throw InputError("merge: the laws give both isotropic (E_Pa, nu) and lattice (C_Pa) constants; "
                     "a law is one or the other");
  return out;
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
  return j;
}

Law law_from_json(const json& j, const std::string& source) {
  std::vector<std::string> top = names_of(kTopKeys, sizeof kTopKeys / sizeof kTopKeys[0]);
  for (const char* k : {"C_Pa", "sigma", "convention", "diagnostics", "provenance"}) top.push_back(k);
  check_keys(j, top, source, "");
  const std::vector<std::string> ck = names_of(kCKeys, 4);

  const json* sigma = nullptr;
  if (j.contains("sigma")) {
    std::vector<std::string> sk = names_of(kTopKeys, sizeof kTopKeys / sizeof kTopKeys[0]);
    sk.push_back("C_Pa");
    check_keys(j["sigma"], sk, source, "sigma.");
    sigma = &j["sigma"];
  }
  Law law;
  read_quantities(law, kTopKeys, j, sigma, source, "");
  if (j.contains("C_Pa")) {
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
  } else if (sigma && sigma->contains("C_Pa")) {
    bad(source, "sigma.C_Pa", "standard errors for C_Pa, which the law does not give");
  }
  if ((law.E_Pa || law.nu) && j.contains("C_Pa"))
    bad(source, "C_Pa", "given together with E_Pa/nu; a law is isotropic or lattice, not both");

  if (!j.contains("convention")) bad(source, "convention", "missing; allowed: \"plane_strain\"");
  if (!j["convention"].is_string() || j["convention"].get<std::string>() != "plane_strain")
    bad(source, "convention", j["convention"].dump() + " is not allowed; allowed: \"plane_strain\"");
  law.convention = "plane_strain";

  if (j.contains("diagnostics")) {
    if (!j["diagnostics"].is_array()) bad(source, "diagnostics", "must be an array of strings");
    for (const auto& d : j["diagnostics"]) {
      if (!d.is_string()) bad(source, "diagnostics", d.dump() + " is not a string");
      law.diagnostics.push_back(d.get<std::string>());
    }
  }
  if (j.contains("provenance")) {
    const json& p = j["provenance"];
    check_keys(p, {"inputs", "granlab_version", "date_utc", "seeds", "fits"}, source, "provenance.");
    auto str = [&](const json& v, const std::string& key) {
      if (!v.is_string()) bad(source, key, v.dump() + " is not a string");
      return v.get<std::string>();
    };
    if (p.contains("inputs")) {
      if (!p["inputs"].is_array()) bad(source, "provenance.inputs", "must be an array");
      for (const auto& in : p["inputs"]) {
        check_keys(in, {"path", "sha256", "kind"}, source, "provenance.inputs[].");
        InputRecord r;
        if (in.contains("path")) r.path = str(in["path"], "provenance.inputs[].path");
        if (in.contains("sha256")) r.sha256 = str(in["sha256"], "provenance.inputs[].sha256");
        if (in.contains("kind")) r.kind = str(in["kind"], "provenance.inputs[].kind");
        law.provenance.inputs.push_back(r);
      }
    }
    if (p.contains("granlab_version"))
      law.provenance.granlab_version = str(p["granlab_version"], "provenance.granlab_version");
    if (p.contains("date_utc")) law.provenance.date_utc = str(p["date_utc"], "provenance.date_utc");
    if (p.contains("seeds")) {
      if (!p["seeds"].is_array()) bad(source, "provenance.seeds", "must be an array of integers");
      for (const auto& s : p["seeds"]) {
        if (!s.is_number_integer()) bad(source, "provenance.seeds", s.dump() + " is not an integer");
        law.provenance.seeds.push_back(s.get<long long>());
      }
    }
    if (p.contains("fits")) {
      if (!p["fits"].is_object()) bad(source, "provenance.fits", "must be an object");
      law.provenance.fits = p["fits"];
    }
  }
  return law;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (temporary file " + tmp + ")");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename the temporary file into place");
  }
}

void write_law(const std::string& path, const Law& law) {
  write_file_atomic(path, law_to_json(law).dump(2) + "\n");
}

Law read_law(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the law file for reading");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON at byte " + std::to_string(e.byte) + " (" + e.what() + ")");
  }
  return law_from_json(j, path);
}

}  // namespace granlab::calibrate
