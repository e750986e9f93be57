#include "sweep/laboratory.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "dem/scene/run_scene.h"
#include "dem/scene/scene_file.h"
#include "dem/labs/wave_lab.h"

namespace granlab::sweep {

namespace {

// granlab run's summary (dem/scene/run_summary.h) at these JSON pointers; the wall time is left out,
// so a table is the same on every machine load and rank count.
const std::vector<std::string> kRunPointers = {
    "/n_particles", "/n_bonds", "/porosity", "/height_m", "/dt_s", "/stable_step/dt_s", "/steps", "/bonds_broken",
    "/contact_builds", "/energy_J_m/kinetic", "/energy_J_m/bond", "/energy_J_m/contact", "/energy_J_m/gravity",
    "/energy_J_m/drive_work", "/energy_J_m/damping", "/energy_J_m/contact_loss", "/energy_J_m/contact_onset", "/energy_J_m/released",
    "/energy_J_m/released_shadow", "/energy_J_m/balance_error"};

std::vector<std::string> run_columns() {
  std::vector<std::string> out;
  for (std::string p : kRunPointers) {
    p.erase(0, 1);
    for (char& c : p)
      if (c == '/') c = '.';
    out.push_back(p);
  }
  return out;
}

std::vector<double> run_scene_job(const SweepTable& t, const Job& j) {
  dem::SceneRunRequest req;
  req.scene = t.scene;
  req.sets = overrides_of(t, j);
  req.progress = false;
  req.describe = false;
  const nlohmann::json s = dem::run_scene(req);
  std::vector<double> out;
  for (const auto& p : kRunPointers) {
    const nlohmann::json::json_pointer ptr(p);
    out.push_back(s.contains(ptr) ? s.at(ptr).get<double>() : std::nan(""));
  }
  return out;
}

std::vector<double> wave_job(const SweepTable& t, const Job& j) {
  const dem::WaveLabResult r = dem::run_wave_lab(dem::load_scene(t.scene, overrides_of(t, j)));
  return {double(r.n_particles),      double(r.n_bonds),         r.porosity,
          r.porosity_bulk,            r.rho_bulk_kg_m3,          r.paper.c_l_m_s,
          r.paper.c_s_m_s,            r.paper.nu,                r.paper.E_over_rho_m2_s2,
          r.physical.c_l_m_s,         r.physical.c_s_m_s,        r.physical.nu,
          r.E_Pa,                     r.dt_s,                    double(r.steps)};
}

}  // namespace

const std::vector<std::string>& columns_of(Laboratory l) {
  static const std::vector<std::string> wave = {
      "n_particles",      "n_bonds",          "porosity",    "porosity_bulk",          "rho_bulk_kg_m3",
      "c_l_paper_m_s",    "c_s_paper_m_s",    "nu_paper",    "E_over_rho_paper_m2_s2", "c_l_physical_m_s",
      "c_s_physical_m_s", "nu_physical",      "E_physical_Pa", "dt_s",                 "steps"};
  static const std::vector<std::string> run = run_columns();
  return l == Laboratory::kRun ? run : wave;
}

std::vector<double> run_job(const SweepTable& t, const Job& j) {
  return t.laboratory == Laboratory::kRun ? run_scene_job(t, j) : wave_job(t, j);
}

}  // namespace granlab::sweep
