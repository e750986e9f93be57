// The network model as the inverse study's starting point (study key start = "network_model";
// docs/network_model.md, "The model as the calibration's start").
//
// The exact estimate of the network model (docs/physics.md section 10.3) on the study's
// packings gives long-wave speeds along the deposition,
//
//     c_l^M(x) = sqrt(C22 / rho_bulk),   c_s^M(x) = sqrt(C66 / rho_bulk),
//
// at a small fraction of a wave run's cost. They are not the laboratory's readings (those are
// the arrival or cycle-count speeds of a finite block with free sides), so one DEM evaluation
// at the study's given start x0 calibrates them: r = c^DEM(x0) / c^M(x0), one ratio per speed.
// The start is then the x at which the corrected model r c^M(x) meets the target speeds:
//
//   - the other free parameter p (bond.alpha, bond.nu, ...), if any, from the speeds' ratio:
//     r_s c_s^M / (r_l c_l^M) = c_s* / c_l* at E_b = E_b(x0), a root bracketed on a grid of
//     its unit box and refined by bisection (E_b scales every bond stiffness, so the ratio
//     does not depend on it); with no root in the bounds, the grid point nearest in log; and
//     when the model's ratio moves by less than the targets' tolerances over the whole box,
//     the speeds cannot resolve p and it stays at the given start;
//   - bond.E_Pa from their level: every stiffness is proportional to E_b, so the speeds scale
//     exactly as sqrt(E_b), and E_b = E_b(x0) / (A_l A_s), A = r c^M / c* at that p (the
//     geometric mean of the two speeds' corrections), clamped to the bounds.
//
// Targets E and nu (instead of c_l and c_s) are turned into target speeds with the DEM
// evaluation's rho_bulk and the isotropic relations of docs/physics.md section 6.1.2.
// The DEM evaluation at x0 is a training evaluation of the objective like any other (cached,
// logged and counted).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "inverse/study.h"

namespace granlab::inverse {

class Objective;

struct NetworkStart {
  std::vector<double> given, x;  // scene values: the study's start and the placed one
  double target_cl = 0, target_cs = 0;    // m/s, in the targets' convention
  double dem_cl = 0, dem_cs = 0;          // the laboratory at the given start
  double model_cl = 0, model_cs = 0;      // the model at the given start (mean over the packings)
  double predicted_cl = 0, predicted_cs = 0;  // the corrected model at x
  int model_evaluations = 0;              // model runs (each over every packing)
  double wall_s = 0;
  std::string note;                       // how p was placed, or why the given start was kept
};

// Places the start as above. Keeps the given one (and says why in `note`) when the DEM
// evaluation at x0 fails.
NetworkStart place_network_start(Objective& objective);

nlohmann::json network_start_json(const Study& s, const NetworkStart& n);

}  // namespace granlab::inverse
