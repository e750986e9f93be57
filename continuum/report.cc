#include "continuum/report.h"

#include <cmath>
#include <iostream>

#include "core/errors.h"

namespace granlab::continuum {

namespace {
nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
template <class T>
nlohmann::json optional(const std::optional<T>& x) { return x ? number_or_null(*x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const Law& law, const std::string& file) {
  check_material(law, file);
  nlohmann::json j{{"file", file}, {"rho_bulk_kg_m3", law.rho_bulk_kg_m3->value}, {"convention", law.convention}};
  if (law.orthotropic())
    j["C_Pa"] = {{"C11", law.C11_Pa->value}, {"C22", law.C22_Pa->value}, {"C12", law.C12_Pa->value},
                 {"C66", law.C66_Pa->value}};
  else
    j["E_Pa"] = law.E_Pa->value, j["nu"] = law.nu->value;
  if (law.K_Ic_Pa_sqrt_m) j["K_Ic_Pa_sqrt_m"] = law.K_Ic_Pa_sqrt_m->value;
  return j;
}

nlohmann::json to_json(const Scene& s, const WaveRun& w) {
  nlohmann::json regions{{"height_m", w.record.region_height_m}, {"sample_dt_s", w.record.dt_s},
                         {"component", w.component == 1 ? "v_y" : "v_x"}, {"velocity_m_s", w.record.velocity}};
  nlohmann::json arrivals = nlohmann::json::array();
  for (double t : w.front_arrival_s) arrivals.push_back(number_or_null(t));
  const auto& e = w.final_energy;
  return {{"experiment", to_string(s.experiment)},
          {"scene", s.file},
          {"plane", s.plane == Plane::kStrain ? "strain" : "stress"},
          {"material", w.info.material},
          {"nodes", w.info.nodes},
          {"elements", w.info.elements},
          {"width_m", s.width_m},
          {"height_m", s.height_m},
          {"dt_s", w.dt_s},
          {"stable_dt_s", w.stable_dt_s},
          {"stable_dt_power_estimate_s", w.omega_power_dt_s},
          {"steps", w.steps},
          {"plane_wave_m_s", w.expected_m_s},
          {"front_arrival_m_s", number_or_null(w.front_m_s)},
          {"front_arrival_time_s", arrivals},
          {"energy_J_per_m", {{"kinetic", e.kinetic_J}, {"strain", e.strain_J}, {"shadow", e.shadow_J},
                              {"boundary_work", e.boundary_work_J}, {"damping", e.damping_J},
                              {"max_ledger_error", w.max_ledger_error}}},
          {"regions", regions}};
}

nlohmann::json to_json(const Scene& s, const StaticRun& r) {
  nlohmann::json j{{"experiment", to_string(s.experiment)},
                   {"scene", s.file},
                   {"plane", s.plane == Plane::kStrain ? "strain" : "stress"},
                   {"material", r.info.material},
                   {"nodes", r.info.nodes},
                   {"elements", r.info.elements},
                   {"width_m", s.width_m},
                   {"height_m", s.height_m},
                   {"load", s.grip ? "grip" : "traction"},
                   {"applied_stress_Pa", r.applied_stress_Pa}};
  if (s.grip) j["applied_strain"] = r.applied_strain, j["stiffness_Pa"] = r.stiffness_Pa;
  if (r.half_length_m > 0) {
    j["half_length_m"] = r.half_length_m;
    j["E_prime_Pa"] = r.E_prime_Pa;
    j["J_J_m2"] = {{"right", r.J_right}, {"left", r.J_left}};
    j["K_I_J_Pa_sqrt_m"] = r.K_J;
    j["K_I_dc_Pa_sqrt_m"] = optional(r.K_dc);
    j["K_I_feddersen_Pa_sqrt_m"] = r.feddersen_K;
    j["strength_Pa"] = optional(r.strength_Pa);
    j["strength_dc_Pa"] = optional(r.strength_dc_Pa);
    if (s.point_stress_m > 0) j["point_stress"] = {{"distance_m", s.point_stress_m}, {"sigma_yy_Pa", optional(r.point_stress_Pa)}};
  }
  return j;
}

nlohmann::json estimators_json(const analysis::WaveRecord& record) {
  try {
    const analysis::WaveSpeeds w = analysis::estimate_wave_speeds(record);
    return {{"arrival_m_s", w.arrival_m_s}, {"arrival_r2", w.arrival_r2}, {"arrival_time_s", w.arrival_time_s},
            {"spectrum_m_s", w.spectrum_m_s}, {"period_s", w.period_s}, {"paper_cycles_m_s", w.paper_cycles_m_s},
            {"cycles", w.cycles}, {"cycle_time_s", w.cycle_time_s},
            {"conventions", "arrival and spectrum (4L/T): physical speeds; paper_cycles: the paper's 2L per cycle"}};
  } catch (const std::exception& e) {
    return {{"error", e.what()}};
  }
}

nlohmann::json run_files(const std::string& law_path, const std::string& scene_path,
                         const std::vector<std::string>& overrides, const std::string& frames) {
  const Law law = read_law(law_path);
  check_material(law, law_path);
  const Scene scene = read_scene(scene_path, overrides);
  std::cerr << "continuum: " << to_string(scene.experiment) << " on " << scene.nx << " x " << scene.ny << " cells\n";
  nlohmann::json out;
  if (scene.experiment == Experiment::kWaveP || scene.experiment == Experiment::kWaveS) {
    const WaveRun w = run_wave(law, scene, frames);
    out = to_json(scene, w);
    out["estimators"] = estimators_json(w.record);
    // The speed along the drive: the estimators' arrival, or the solver's own front arrival
    // when the estimators cannot read the record (0 when neither can).
    const bool p = scene.experiment == Experiment::kWaveP;
    const double front = out["front_arrival_m_s"].is_number() ? out["front_arrival_m_s"].get<double>() : 0.0;
    out[p ? "c_l_m_s" : "c_s_m_s"] = out["estimators"].value("arrival_m_s", front);
  } else {
    if (!frames.empty())
      throw InputError("--frames: " + std::string(to_string(scene.experiment)) + " is a static experiment; frames are written by the "
                       "wave experiments (wave_p, wave_s)");
    out = to_json(scene, run_static(law, scene));
  }
  out["law"] = to_json(law, law_path);
  return out;
}

}  // namespace granlab::continuum
