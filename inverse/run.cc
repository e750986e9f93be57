#include "inverse/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "dem/bond_kernel.h"
#include "dem/scene/scene_file.h"
#include "dem/scene/size_estimate.h"
#include "ensemble/ensemble.h"
#include "inverse/inverse.h"
#include "inverse/laboratories.h"
#include "inverse/report.h"
#include "inverse/stages.h"
#include "inverse/study.h"
#include "inverse/wall_clock.h"

namespace granlab::inverse {

namespace {

// The lowest and highest value each target's output took over the evaluations that ran.
nlohmann::json range_over_evaluations(const Study& study, const Objective& objective) {
  nlohmann::json range = nlohmann::json::object();
  for (const auto& t : study.targets) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& e : objective.evaluations()) {
      const double v = output_for(t, e.y);
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (lo <= hi) range[quantity_name(t.quantity)] = {lo, hi};
  }
  return range;
}

// Packings of a small sample go side by side on the threads (ensemble/ensemble.h); the plan says so.
ensemble::Options plan_threads(const Study& study) {
  const dem::SetupEstimate e = dem::estimate_setup(dem::load_scene(study.scene, study.fixed));
  const ensemble::Options o{dem::runs_on_one_thread(std::size_t(e.particles), std::size_t(e.bonds))};
  if (ensemble::is_root())
    std::cerr << "inverse: " << ensemble::size() << " rank(s), each " << ensemble::describe_threads(o) << " ("
              << dem::describe(e) << ")\n";
  return o;
}

}  // namespace

std::string default_log_path(const std::string& study) {
  return std::filesystem::path(study).stem().string() + ".inverse.h5";
}

nlohmann::json run_inverse(const RunOptions& o) {
  const Study study = load_study(o.study);
  const ensemble::Options threads = plan_threads(study);
  const std::string log = o.log.empty() ? default_log_path(o.study) : o.log;
  Objective objective(study, wave_lab_model(study), log, o.fresh, true, threads);
  const StudyResult r = run_study(objective, true);
  nlohmann::json j = result_json(study, r, log);
  if (find_target(study, Quantity::kKIc))
    j["derived"] = {{"bond.K_Ic_Pa_sqrt_m", r.best.y[kBondKIc]},
                    {"K_Ic_per_bond_K_Ic", r.best.y[kKIcPerBondKIc]},
                    {"a0_m", r.best.y[kA0]}};
  j["range_over_evaluations"] = range_over_evaluations(study, objective);
  if (o.verify || !study.verify_seeds.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    j["verification"] = verify(study, r.best, study.verify_seeds, threads);
    j["verification"]["wall_s"] = seconds_since(t0);
  }
  if (o.predict_table1 || study.predict_table1) {
    const auto t0 = std::chrono::steady_clock::now();
    j["table1"] = predict_table1(study, r.best, threads);
    j["table1"]["wall_s"] = seconds_since(t0);
  }
  return j;
}

}  // namespace granlab::inverse
