// The network model on a scene's sample (docs/network_model.md): the sample built as the
// wave laboratory builds it, a window (the deposit's bulk window, dem/porosity.h, or the
// whole box), the three estimates of network/effective_elastic.h with their moduli, wave
// speeds and ratios to the exact one, and beside them the static DEM uniaxial test along and
// across the deposition (dem/labs/uniaxial.h) on the whole sample.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dem/porosity.h"
#include "dem/world.h"
#include "network/effective_elastic.h"

namespace granlab::network {

// InputError (naming --window) for a window that is neither "bulk" nor "full".
void check_window_kind(const std::string& kind);

// The rectangle that picks a window's particles: "bulk": dem::bulk_window of the box
// [0, box width]; "full": the box [0, box width] x [0, highest top], which is also the box that
// closes the surface's cells (docs/physics.md section 10.1). InputError for another name.
dem::Window sample_window(const dem::World& w, const std::string& kind);

struct NetworkReport {
  ElasticEstimates estimates;
  double rho_bulk_kg_m3 = 0;  // disk material density times the window's cells' solid fraction
  nlohmann::json json;
};

// `granlab network`: the window's name is checked before the scene is read. uniaxial: also
// run the static DEM uniaxial test along and across (two sparse solves).
NetworkReport network_report(const std::string& scene, const std::vector<std::string>& sets,
                             const std::string& window_kind, bool uniaxial = true);

// The JSON of one estimate: C (Pa), uniaxial moduli, wave speeds at rho_bulk and, when
// `exact` is given, the ratios of C11, C22, C12, C66 to it (null where the exact entry is
// zero to round-off).
nlohmann::json estimate_json(const Eigen::Matrix3d& C, double rho_bulk_kg_m3, const Eigen::Matrix3d* exact);

}  // namespace granlab::network
