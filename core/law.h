// The law file: the constitutive constants a fit produced, with their standard errors and
// where they came from (docs/cli.md, "granlab calibrate ... --json and the law file"):
//
//   { "E_Pa", "nu", "rho_bulk_kg_m3", "K_Ic_Pa_sqrt_m", "a0_m",
//     "C_Pa": {"C11", "C22", "C12", "C66"},          (a lattice material, in place of E_Pa, nu)
//     "sigma": {same keys, standard errors; "C_Pa": {...}},
//     "convention": "plane_strain",
//     "diagnostics": ["..."],
//     "provenance": {"inputs": [{"path", "sha256", "kind"}], "granlab_version", "date_utc",
//                    "seeds": [...], "fits": {kind: {...details of the fit...}}, "note"} }
//
// A quantity a fit did not determine is absent, never zero; a standard error the fit could not
// estimate is absent from "sigma". read_law validates every key and value and throws
// InputError naming the file, the key, the value and what is allowed.
//
// Why in core: calibrate writes the law and the continuum runs it, and calibrate runs the
// continuum (its fits through the continuum), so the one law type and its one reader must lie
// below both. It is plain data and JSON, no physics; what a solver needs of a law (the
// continuum's material, continuum/material.h) stays with that solver.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granlab {

// A fitted quantity: its value and, when the data allow one, its standard error.
struct Estimate {
  double value = 0.0;
  std::optional<double> sigma;  // one standard error; absent when the fit cannot estimate it
};

struct InputRecord {
  std::string path;
  std::string sha256;  // hex, of the file's bytes
  std::string kind;    // elastic, lattice, griffith
};

struct Provenance {
  std::vector<InputRecord> inputs;
  std::string granlab_version;
  std::string date_utc;            // ISO 8601, e.g. 2025-01-31T12:00:00Z
  std::vector<long long> seeds;
  nlohmann::json fits = nlohmann::json::object();  // kind -> fit details
  // Where the numbers of a hand-written law come from (a fit leaves it empty, and an empty
  // note is not written).
  std::string note;
};

struct Law {
  std::optional<Estimate> E_Pa, nu, rho_bulk_kg_m3, K_Ic_Pa_sqrt_m, a0_m;
  std::optional<Estimate> C11_Pa, C22_Pa, C12_Pa, C66_Pa;  // "C_Pa"
  std::string convention = "plane_strain";
  std::vector<std::string> diagnostics;
  Provenance provenance;
  // A lattice (orthotropic) law: it gives C_Pa in place of E_Pa, nu.
  bool orthotropic() const { return C11_Pa || C22_Pa || C12_Pa || C66_Pa; }
};

// Laws given by their constants alone (no standard errors, no provenance): E, nu (3D
// constants) and the bulk density; or the plane stiffness C on the axes x, y.
Law isotropic_law(double E_Pa, double nu, double rho_kg_m3);
Law orthotropic_law(double C11_Pa, double C22_Pa, double C12_Pa, double C66_Pa, double rho_kg_m3);

// The scalar quantities of a law with their keys in the file, the lattice constants as
// "C_Pa.C11" and so on: what code that treats every quantity alike (merging laws) loops over.
struct LawQuantity {
  std::string key;
  std::optional<Estimate> Law::*field;
};
const std::vector<LawQuantity>& law_quantities();

nlohmann::json law_to_json(const Law& law);
// `source` names the origin in messages (a file path).
Law law_from_json(const nlohmann::json& j, const std::string& source);

// Writes to a temporary file beside `path`, then renames it: no partial file on failure.
void write_law(const std::string& path, const Law& law);
Law read_law(const std::string& path);

}  // namespace granlab
