#include "python/labs.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "calibrate/law.h"
#include "continuum/report.h"
#include "core/errors.h"
#include "core/format.h"
#include "core/law.h"
#include "core/output.h"
#include "core/result_check.h"
#include "dem/crack_growth.h"
#include "dem/scene/run_options.h"
#include "dem/scene/run_summary.h"
#include "results/run.h"
#include "dem/scene/scene_file.h"
#include "dem/simulation.h"
#include "dem/labs/wave_lab.h"
#include "inverse/run.h"
#include "lab/wave_report.h"
#include "python/call.h"
#include "python/convert.h"

namespace granlab::python {

namespace {

// What `granlab run --json` prints (dem/scene/run_summary.h), and what a script also wants to know.
nlohmann::json run_summary(const dem::Scene& sc, const dem::PreparedRun& pr, const dem::RunResult& r) {
  nlohmann::json j = results::to_json(dem::run_summary(sc, pr.world, pr.stable, pr.options, r));
  j["stopped_on_break"] = r.stopped_on_break;
  j["plan"] = r.plan.describe();
  return j;
}

py::dict ledger_arrays(const dem::Ledger& l) {
  std::vector<double> balance(l.kinetic.size());
  for (std::size_t k = 0; k < balance.size(); ++k) balance[k] = l.balance_error(k);
  py::dict e;
  for (const dem::LedgerField& field : dem::kLedgerFields) e[field.name] = array(l.*field.series);
  e["balance_error"] = array(balance);
  return e;
}

py::dict history(const dem::WaveTest& t) {
  py::dict h;
  h["time_s"] = array(t.run.time_s);
  h["region_velocity"] = matrix(t.run.region_velocity);
  h["region_height_m"] = array(t.record.region_height_m);
  h["drive_end_s"] = t.record.drive_end_s;
  return h;
}

py::object law_dict(const Law& law) {
  const nlohmann::json j = law_to_json(law);
  result::check_finite(j, "calibrate");
  return to_python(j);
}

}  // namespace

py::dict run(const py::object& scene_or_path, const Sets& overrides, bool progress) {
  const dem::Scene sc = resolve_scene(scene_or_path, overrides);
  struct Done {
    dem::PreparedRun prepared;
    dem::RunResult result;
  };
  const Done d = without_gil([&] {
    dem::PreparedRun pr = dem::prepare_run(sc);
    dem::CrackLog breaks;  // the run's break log; only an HDF5 output would keep it
    if (sc.crack_growth) pr.options.evolution = dem::make_crack_growth(dem::CrackLaw{}, &breaks, false);
    pr.options.progress = progress;
    dem::RunResult r = dem::run(pr.world, pr.options, pr.stable);
    pr.options.evolution = {};  // it points at `breaks`, which ends here
    return Done{std::move(pr), std::move(r)};
  });
  const nlohmann::json summary = run_summary(sc, d.prepared, d.result);
  result::check_finite(summary, "run");
  py::dict out = to_python(summary);
  const dem::World& w = d.prepared.world;
  out["time_s"] = array(d.result.time_s);
  out["region_velocity"] = matrix(d.result.region_velocity);
  out["reaction_x_N_m"] = array(d.result.reaction_x_N_m);
  out["reaction_y_N_m"] = array(d.result.reaction_y_N_m);
  // The summary's energies are the state after the last step; the arrays are the samples'.
  if (summary.contains("energy_J_m")) out["energy_final_J_m"] = to_python(summary["energy_J_m"]);
  out["energy_J_m"] = ledger_arrays(d.result.ledger);
  py::dict particles;
  particles["x"] = array(w.p.x);
  particles["y"] = array(w.p.y);
  particles["vx"] = array(w.p.vx);
  particles["vy"] = array(w.p.vy);
  particles["phi"] = array(w.p.phi);
  particles["w"] = array(w.p.w);
  particles["r"] = array(w.p.r);
  out["particles"] = particles;
  py::dict bonds;
  bonds["i"] = array(w.bonds.i);
  bonds["j"] = array(w.bonds.j);
  bonds["broken"] = bool_array(w.bonds.broken);
  bonds["crack_half_width_m"] = array(w.bonds.c);
  out["bonds"] = bonds;
  return out;
}

py::dict wave(const py::object& scene_or_path, const Sets& overrides, bool progress) {
  const dem::Scene sc = resolve_scene(scene_or_path, overrides);
  const dem::WaveLabResult r = without_gil([&] { return dem::run_wave_lab(sc, progress); });
  const nlohmann::json j = lab::wave_json(r);
  result::check_finite(j, "wave");
  py::dict out = to_python(j);
  py::dict histories;
  histories["p"] = history(r.p);
  histories["s"] = history(r.s);
  out["histories"] = histories;
  return out;
}

py::object griffith(const lab::GriffithSweepOptions& o) {
  // The command line's option parser holds --large-scale to 1-8; here the library call must.
  check_option_range("--large-scale", o.large_scale, 1, 8);
  if (!o.out.empty()) output::check_dir("--out", o.out);
  if (!o.plot.empty()) output::check_file("--plot", o.plot);
  return to_python(without_gil([&] { return lab::run_griffith_sweep(o); }));
}

py::object calibrate_elastic(const std::filesystem::path& csv) {
  return law_dict(without_gil([&] { return calibrate::calibrate_elastic(csv.string()); }).law);
}

py::object calibrate_lattice(const std::filesystem::path& csv) {
  return law_dict(without_gil([&] { return calibrate::calibrate_lattice(csv.string()); }).law);
}

py::object calibrate_griffith(const std::filesystem::path& csv, std::optional<double> width_m,
                              const std::string& loss, double loss_scale, double regime_tolerance) {
  // What the command line's option checks refuse (apps/cmd_calibrate.cc), worded for the call.
  if (width_m && !(*width_m > 0))
    throw InputError("width_m: value " + short_number(*width_m) + " is out of range; allowed: a number > 0");
  if (loss != "none" && loss != "huber" && loss != "cauchy")
    throw InputError("loss '" + loss + "': allowed are none, huber, cauchy");
  if (!(loss_scale > 0))
    throw InputError("loss_scale: value " + short_number(loss_scale) + " is out of range; allowed: a number > 0");
  if (!(regime_tolerance >= 1e-6 && regime_tolerance <= 1.0))
    throw InputError("regime_tolerance: value " + short_number(regime_tolerance) +
                     " is out of range; allowed: 1e-06 to 1");
  calibrate::GriffithOptions options;
  options.loss = loss == "huber" ? calibrate::RobustLoss::kHuber
               : loss == "cauchy" ? calibrate::RobustLoss::kCauchy
                                  : calibrate::RobustLoss::kNone;
  options.loss_scale = loss_scale;
  options.regime_tolerance = regime_tolerance;
  return law_dict(without_gil([&] { return calibrate::calibrate_griffith(csv.string(), width_m, options); }).law);
}

py::object continuum(const std::filesystem::path& law, const std::filesystem::path& scene, const Sets& overrides) {
  const nlohmann::json j = without_gil([&] { return continuum::run_files(law.string(), scene.string(), overrides); });
  result::check_finite(j, "continuum");
  return to_python(j);
}

py::object inverse(const std::filesystem::path& study, const std::optional<std::filesystem::path>& log, bool fresh,
                   bool verify, bool predict_table1) {
  inverse::RunOptions o;
  o.study = study.string();
  o.log = log ? log->string() : "";
  o.fresh = fresh;
  o.verify = verify;
  o.predict_table1 = predict_table1;
  output::check_file("--log", o.log.empty() ? inverse::default_log_path(o.study) : o.log, {o.study});
  const nlohmann::json j = without_gil([&] { return inverse::run_inverse(o); });
  result::check_finite(j, "inverse");
  return to_python(j);
}

}  // namespace granlab::python
