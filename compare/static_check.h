// Step 4 of the end-to-end check: the quasi-static uniaxial stiffness of the wave sample, an
// experiment no law was fitted to. The DEM network between two grips (dem/labs/uniaxial.h) against
// the continuum block between the grips' mean heights, with each law; along the deposition
// and across it (the sample turned by -90 degrees, gripped at its side columns).
#pragma once
#include <nlohmann/json.hpp>

#include "compare/wave_check.h"
#include "core/law.h"
#include "dem/labs/wave_lab.h"

namespace granlab::compare {

// compare.json's "static_stiffness": grip-to-grip and gauge (extensometer) stiffness, DEM and
// continuum, for the isotropic laws and the orthotropic one; "horizontal" across.
nlohmann::json compare_static(const WaveLaws& laws, const Law& orthotropic_law, const dem::WaveLabResult& d);

}  // namespace granlab::compare
