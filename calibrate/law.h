// The laws the fits make (the law file itself, its type and its one reader and writer, is
// core/law.h): each fit's constants with their standard errors, the fit's details under
// provenance.fits[kind], the input files hashed; and the steps of `granlab calibrate`
// (docs/cli.md): read a file, fit, make the law.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/elastic.h"
#include "calibrate/estimate.h"
#include "calibrate/griffith.h"
#include "calibrate/lattice.h"
#include "core/law.h"

namespace granlab::calibrate {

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

// Details of each fit as JSON (also what `--json` prints under provenance.fits).
nlohmann::json fit_to_json(const ElasticFit& fit);
nlohmann::json fit_to_json(const LatticeFit& fit);
nlohmann::json fit_to_json(const GriffithFit& fit);

// `granlab calibrate elastic|lattice|griffith FILE`: the file read, its fit, and the law with
// the file's provenance (the command prints the fit and writes the law).
struct ElasticCalibration {
  ElasticData data;
  ElasticFit fit;
  Law law;
};
ElasticCalibration calibrate_elastic(const std::string& csv_path);

struct LatticeCalibration {
  LatticeData data;
  LatticeFit fit;
  Law law;
};
LatticeCalibration calibrate_lattice(const std::string& csv_path);

// width_m: the strip width when the CSV has no width_m column. The law records the robust
// loss under provenance.fits.griffith.loss.
struct GriffithCalibration {
  GriffithData data;
  GriffithFit fit;
  Law law;
};
GriffithCalibration calibrate_griffith(const std::string& csv_path, std::optional<double> width_m,
                                       const GriffithOptions& options);
const char* to_string(RobustLoss loss);

// `granlab calibrate merge LAW...`: the law files read and merged, each recorded (hashed) as an
// input of kind "law".
Law merge_law_files(const std::vector<std::string>& paths);

}  // namespace granlab::calibrate
