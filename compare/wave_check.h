// Steps 2-3 of the end-to-end check: the DEM's wave tests repeated on the continuum, on each
// DEM sample's own block, region by region. The main law is judged by the spectrum (the
// reading it was fitted to); the arrival law and the plane-wave law by arrival, theirs.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/wave_estimators.h"
#include "core/law.h"
#include "dem/labs/wave_lab.h"

namespace granlab::compare {

// The three isotropic laws of the wave sample (wave_fit.h).
struct WaveLaws {
  const Law& main;     // spectrum through the continuum
  const Law& arrival;  // arrival through the continuum
  const Law& plane;    // Eqs. 2-3
};

// One wave comparison (P and S) of a DEM sample against the continuum with each law. With
// `plots`, writes out/overlay_<tag>p.png and out/overlay_<tag>s.png; `what` names the sample
// in titles and progress.
nlohmann::json compare_wave(const WaveLaws& laws, const dem::WaveLabResult& d, double drive_s, const std::string& out,
                            const std::string& tag, const std::string& what, bool plots = true);

// The same comparison on twice-as-tall samples (540 disks, same box, with the wave sample's
// scene overrides `sets`) of seeds 1..seeds: seed 1 region by region (overlays, "wave_tall")
// and the mean over the seeds ("wave_tall_mean"), put into j. One packing scatters by the
// seed spread, the law is a mean.
void compare_tall_waves(const WaveLaws& laws, const std::string& scene, const std::vector<std::string>& sets, int seeds,
                        double drive_s, const std::string& out, nlohmann::json& j);

// DEM (solid) against continuum (dashed), one panel per region, top region first.
void overlay(const std::string& path, const std::string& title, const analysis::WaveRecord& dem,
             const analysis::WaveRecord& continuum);

}  // namespace granlab::compare
