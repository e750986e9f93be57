// Step 1 of the end-to-end check: the laws of the paper's wave sample, E, nu from several
// packings fitted through the continuum (calibrate/continuum_fit.h), and the orthotropic
// constants from the spectrum along and across the deposition (calibrate/orthotropic_fit.h).
//
// Two readings of the same records (calibrate::WaveReading). The law the checks use is the
// spectrum one (kLawReading, common.h); the arrival law is kept beside, as is the plane-wave
// law (Eqs. 2-3, the arrival readings taken as plane-wave speeds), so that the report shows
// what each reading does.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/continuum_fit.h"
#include "calibrate/orthotropic_fit.h"
#include "core/law.h"
#include "dem/labs/wave_lab.h"

namespace granlab::compare {

struct WaveFit {
  Law law;              // spectrum through the continuum (the law the checks use): law_wave.json
  Law arrival_law;      // arrival through the continuum: law_wave_arrival.json
  Law plane_law;        // Eqs. 2-3, the arrival speeds read as plane-wave speeds: law_wave_plane.json
  Law orthotropic_law;  // C11..C66 from the spectrum along and across: law_wave_orthotropic.json
  calibrate::ContinuumElasticFit fit, arrival_fit;
  calibrate::ContinuumOrthotropicFit orthotropic_fit;
  dem::WaveLabResult seed1;  // the sample the "same test" comparison uses
  nlohmann::json packings = nlohmann::json::array();
};

// The DEM wave tests of `seeds` packings of `scene` (with the overrides `sets`) and the four
// fits; writes the readings (elastic_waves.csv, elastic_waves_spectrum.csv) and the four law
// files under `out`.
WaveFit fit_wave_law(const std::string& scene, const std::vector<std::string>& sets, const std::string& out, int seeds,
                     double drive_s);

// The fit's part of compare.json: "laws" (wave, wave_plane, wave_arrival, wave_orthotropic,
// each with its file name), "packings", "wave_fit_orthotropic" and the fits' own checks
// (fitted, not predictions) "wave_fit" and "wave_fit_arrival".
void put_wave_fit(const WaveFit& f, nlohmann::json& j);

}  // namespace granlab::compare
