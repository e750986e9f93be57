// The law file: the constitutive constants a fit produced, with their standard errors and
// where they came from (cli.md, "granlab calibrate ... --json and the law file"):
//
//   { "E_Pa", "nu", "rho_bulk_kg_m3", "K_Ic_Pa_sqrt_m", "a0_m",
//     "C_Pa": {"C11", "C22", "C12", "C66"},          (a lattice material, in place of E_Pa, nu)
//     "sigma": {same keys, standard errors; "C_Pa": {...}},
//     "convention": "plane_strain",
//     "diagnostics": ["..."],
//     "provenance": {"inputs": [{"path", "sha256", "kind"}], "granlab_version", "date_utc",
//                    "seeds": [...], "fits": {kind: {...details of the fit...}}} }
//
// A quantity a fit did not determine is absent, never zero; a standard error the fit could not
// estimate is absent from "sigma". read_law validates every key and value and throws
// InputError naming the file, the key, the value and what is allowed.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/elastic.h"
#include "calibrate/estimate.h"
#include "calibrate/griffith.h"
#include "calibrate/lattice.h"

namespace granlab::calibrate {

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
};

struct Law {
  std::optional<Estimate> E_Pa, nu, rho_bulk_kg_m3, K_Ic_Pa_sqrt_m, a0_m;
  std::optional<Estimate> C11_Pa, C22_Pa, C12_Pa, C66_Pa;  // "C_Pa"
  std::string convention = "plane_strain";
  std::vector<std::string> diagnostics;
  Provenance provenance;
};

// A provenance for `input_path` (hashed now) with this build's version and the current UTC time.
Provenance make_provenance(const std::string& input_path, const std::string& kind,
                           const std::vector<long long>& seeds);

// The law of a fit, the fit's details under provenance.fits[kind].
Law law_from_fit(const ElasticFit& fit, Provenance provenance);
Law law_from_fit(const LatticeFit& fit, Provenance provenance);
Law law_from_fit(const GriffithFit& fit, Provenance provenance);

// One law from several (an elastic and a Griffith law, say). A key given by two laws is an
// InputError; inputs, seeds, fits and diagnostics are concatenated.
Law merge_laws(const std::vector<Law>& laws, const std::vector<std::string>& names);

nlohmann::json law_to_json(const Law& law);
// `source` names the origin in messages (a file path).
Law law_from_json(const nlohmann::json& j, const std::string& source);

// Writes to a temporary file beside `path`, then renames it: no partial file on failure.
void write_law(const std::string& path, const Law& law);
Law read_law(const std::string& path);

// Writes `text` to `path` atomically (temporary file + rename). Throws std::runtime_error.
void write_file_atomic(const std::string& path, const std::string& text);

// Details of each fit as JSON (also what `--json` prints under provenance.fits).
nlohmann::json fit_to_json(const ElasticFit& fit);
nlohmann::json fit_to_json(const LatticeFit& fit);
nlohmann::json fit_to_json(const GriffithFit& fit);

}  // namespace granlab::calibrate
