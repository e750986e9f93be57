// granlab continuum LAW.json SCENE [--set key=value]... [--json]
// The continuum end-to-end check (physics.md 7): the fitted law on the DEM experiment's
// geometry and boundary conditions. Wave tests: region histories and wave speeds (the shared
// estimators of analysis/ plus the solver's own front arrival); tension: K_I and strength;
// static_uniaxial: the stiffness between grips.
#include <iostream>
#include <memory>

#include "analysis/wave_estimators.h"
#include "apps/commands.h"
#include "continuum/report.h"

namespace granlab::app {

namespace {

struct ContinuumOptions {
  std::string law_file, scene_file;
  std::vector<std::string> sets;
  bool json = false;
};

nlohmann::json estimators(const analysis::WaveRecord& record) {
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

void run(const ContinuumOptions& o) {
  using namespace granlab::continuum;
  // 1. Load and validate.
  const Law law = read_law(o.law_file);
  const Scene scene = read_scene(o.scene_file, o.sets);
  std::cerr << "continuum: " << to_string(scene.experiment) << " on " << scene.nx << " x " << scene.ny << " cells\n";
  // 2. Run.
  nlohmann::json out;
  if (scene.experiment == Experiment::kWaveP || scene.experiment == Experiment::kWaveS) {
    const WaveRun w = run_wave(law, scene);
    out = to_json(scene, w);
    out["estimators"] = estimators(w.record);
    const bool p = scene.experiment == Experiment::kWaveP;
    out[p ? "c_l_m_s" : "c_s_m_s"] = out["estimators"].value("arrival_m_s", out["front_arrival_m_s"].is_number() ? out["front_arrival_m_s"].get<double>() : 0.0);
  } else {
    out = to_json(scene, run_static(law, scene));
  }
  out["law"] = to_json(law);
  // 3. Write.
  if (o.json) {
    std::cout << out.dump() << "\n";
    return;
  }
  nlohmann::json brief = out;
  brief.erase("regions");
  std::cout << brief.dump(2) << "\n";
}

}  // namespace

void register_continuum(CLI::App& app) {
  auto o = std::make_shared<ContinuumOptions>();
  auto* cmd = app.add_subcommand("continuum", "The continuum solver (explicit plane FEM) on the DEM experiment");
  cmd->add_option("LAW", o->law_file, "law file (JSON: E_Pa, nu or C_Pa {C11, C22, C12, C66}; rho_bulk_kg_m3; K_Ic_Pa_sqrt_m)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("SCENE", o->scene_file, "continuum scene (TOML, e.g. data/continuum/wave_p.toml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", o->sets, "override a scene key: dotted.key=value (repeatable)")->allow_extra_args(false);
  cmd->add_flag("--json", o->json, "print one JSON object on stdout");
  cmd->callback([o] { run(*o); });
}

}  // namespace granlab::app
