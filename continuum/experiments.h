// The paper's two experiments on the continuum, with the DEM scene's geometry and boundary
// conditions (docs/physics.md sections 6 and 7): wave tests (explicit) and strength / stiffness
// (static, linear elastic).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "analysis/wave_estimators.h"
#include "continuum/scene.h"
#include "core/law.h"

namespace granlab::continuum {

struct RunInfo {
  int nodes = 0, elements = 0;
  std::string material;
};

struct WaveRun {
  RunInfo info;
  analysis::WaveRecord record;  // the six bands' velocity along the drive, for the shared estimators
  int component = 1;            // 1: v_y (P), 0: v_x (S)
  double expected_m_s = 0.0;    // plane-wave speed of the law along the drive: c_l (P), c_s (S)
  // Front arrival: first time a band reaches half the drive speed (or half its own peak, if
  // smaller); speed = least-squares slope of band height against arrival time.
  double front_m_s = 0.0;
  std::vector<double> front_arrival_s;
  double dt_s = 0.0, stable_dt_s = 0.0, omega_power_dt_s = 0.0;
  long steps = 0;
  EnergySample final_energy;
  double max_ledger_error = 0.0;
};
// With `frames` (an F.xmf path), ParaView frames of the run are written there (continuum/frames.h).
WaveRun run_wave(const Law& law, const Scene& scene, const std::string& frames = "");

struct StaticRun {
  RunInfo info;
  double applied_stress_Pa = 0.0;  // reaction on the top / width (grip) or the traction
  double applied_strain = 0.0;     // grip displacement / height (grip loading)
  double stiffness_Pa = 0.0;       // applied stress / applied strain (grip loading)
  // Applied stress over the strain between the node rows nearest a quarter and three quarters
  // of the height (mean u_y of each row): an extensometer, free of the grips' end zones.
  double gauge_stiffness_Pa = 0.0;
  // Crack (tension with a crack): as meshed, after snapping the tips to nodes.
  double half_length_m = 0.0;
  double E_prime_Pa = 0.0;
  double J_right = 0.0, J_left = 0.0;   // J/m^2 at the applied stress
  double K_J = 0.0;                     // sqrt(E' (J_right + J_left)/2)
  std::optional<double> K_dc;           // displacement correlation (if enough face nodes)
  std::optional<double> strength_Pa;    // sigma_c = K_Ic sigma / K_I(sigma), if the law has K_Ic
  std::optional<double> strength_dc_Pa;
  double feddersen_K = 0.0;             // sigma sqrt(pi a) sqrt(sec(pi a / W)), for reference
  // crack.point_stress_m > 0: the opening stress sigma_yy on the crack plane that far ahead
  // of the right tip, at the applied stress (the mean over the elements that hold the point).
  std::optional<double> point_stress_Pa;
};
StaticRun run_static(const Law& law, const Scene& scene);

}  // namespace granlab::continuum
