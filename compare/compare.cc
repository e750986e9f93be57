#include "compare/compare.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "compare/common.h"
#include "compare/static_check.h"
#include "compare/strength_check.h"
#include "compare/wave_check.h"
#include "compare/wave_fit.h"
#include "core/data_dir.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/law.h"
#include "dem/labs/griffith.h"
#include "dem/scene/scene.h"
#include "lab/crack_list.h"

namespace granlab::compare {

namespace {

using nlohmann::json;

json or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// The numbers the targets are judged by (report, "Against the targets"): the main law's, then
// the plane-wave and arrival laws' (each by arrival).
void put_agreement(const StrengthAgreement& s, json& j) {
  const json& st = j["static_stiffness"];
  const bool across = st.contains("horizontal");
  j["agreement"] = {
      {"wave_c_l", j["wave"]["relative_error"]["c_l"]},
      {"wave_c_s", j["wave"]["relative_error"]["c_s"]},
      {"wave_tall_c_l", j["wave_tall_mean"]["relative_error"]["c_l"]},
      {"wave_tall_c_s", j["wave_tall_mean"]["relative_error"]["c_s"]},
      {"wave_tall_seed1_c_l", j["wave_tall"]["relative_error"]["c_l"]},
      {"wave_tall_seed1_c_s", j["wave_tall"]["relative_error"]["c_s"]},
      {"wave_arrival_c_l", j["wave"]["arrival_relative_error"]["c_l"]},
      {"wave_arrival_c_s", j["wave"]["arrival_relative_error"]["c_s"]},
      {"wave_tall_arrival_c_l", j["wave_tall_mean"]["arrival_relative_error"]["c_l"]},
      {"wave_tall_arrival_c_s", j["wave_tall_mean"]["arrival_relative_error"]["c_s"]},
      {"static_stiffness", st["relative_error"]},
      {"static_stiffness_orthotropic_law", st["orthotropic_law"]["relative_error"]},
      {"static_gauge", st["gauge"]["relative_error"]},
      {"static_stiffness_across", across ? st["horizontal"]["relative_error"] : json(nullptr)},
      {"static_stiffness_across_orthotropic_law",
       across ? st["horizontal"]["orthotropic_law"]["relative_error"] : json(nullptr)},
      {"reading", calibrate::to_string(kLawReading)},
      {"paper_flat_N_ge_6_max_abs", or_null(s.paper_flat_N_ge_6_max_abs)},
      {"paper_flat_point_stress_max_abs", or_null(s.point_stress_max_abs)},
      {"targets", {{"wave", 0.03}, {"static_stiffness", 0.05}, {"paper_flat_N_ge_6", 0.10}}}};
  for (const char* law : {"plane_wave_law", "arrival_law"})
    j[std::string("agreement_") + law] = {
        {"reading", "arrival"},
        {"wave_c_l", j["wave"][law]["relative_error"]["c_l"]},
        {"wave_c_s", j["wave"][law]["relative_error"]["c_s"]},
        {"wave_tall_c_l", j["wave_tall_mean"][law]["relative_error"]["c_l"]},
        {"wave_tall_c_s", j["wave_tall_mean"][law]["relative_error"]["c_s"]},
        {"static_stiffness", j["static_stiffness"][law]["relative_error"]}};
}

// The fewest crack lengths of the large-sample fits: power_a0 has three parameters (A, m, a0),
// and the Griffith regime takes 3 points or more (calibrate/griffith.h).
constexpr std::size_t kFewestLargeCracks = 3;

}  // namespace

void check_options(const CompareOptions& opt) {
  check_option_range("--seeds", opt.seeds, 1, kMaxSeeds);
  check_option_range("--paper-max-crack", opt.paper_max_crack, 1, kMaxPaperCrack);
  output::check_dir("--out", opt.out);
}

std::vector<int> parse_large_cracks(const std::string& option, const std::string& list) {
  // A crack of N bonds fits in the large sample's row of columns with a bond either side.
  return lab::parse_crack_list(option, list, dem::large_spec(kLargeSampleScale).columns - 2, kFewestLargeCracks);
}

std::vector<std::string> sample_sets(const CompareOptions& opt) {
  return with_sets({"sample.deposit.trim=" + opt.trim}, opt.sets);
}

std::string sample_trim(const CompareOptions& opt) {
  return name_of(dem::load_scene(data_path("scenes/paper_wave.toml"), sample_sets(opt)).deposit.trim, dem::kTrimNames);
}

json run_compare(const CompareOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string scene = data_path("scenes/paper_wave.toml");
  const std::vector<std::string> sets = sample_sets(opt);
  // Read first, so that a bad --set stops the run before anything is written.
  const double drive_s = dem::load_scene(scene, sets).drives.at(0).until_s;
  const std::string trim = sample_trim(opt);
  std::filesystem::create_directories(opt.out);
  json j;
  if (!opt.sets.empty()) j["scene_overrides"] = opt.sets;
  j["sample_trim"] = trim;

  std::fprintf(stderr, "[compare 1/6] E, nu from the paper's wave sample (deposit trim %s), %d packings, through the continuum\n",
               trim.c_str(), opt.seeds);
  const WaveFit wf = fit_wave_law(scene, sets, opt.out, opt.seeds, drive_s);
  put_wave_fit(wf, j);
  const WaveLaws laws{wf.law, wf.arrival_law, wf.plane_law};

  std::fprintf(stderr, "[compare 2/6] the same wave test on the continuum, region by region (fitted)\n");
  j["wave"] = compare_wave(laws, wf.seed1, drive_s, opt.out, "", "same sample (seed 1)");

  std::fprintf(stderr, "[compare 3/6] unseen: twice-as-tall samples (540 disks, same box), %d packings\n", opt.seeds);
  compare_tall_waves(laws, scene, sets, opt.seeds, drive_s, opt.out, j);

  std::fprintf(stderr, "[compare 4/6] unseen: quasi-static uniaxial stiffness of the wave sample\n");
  j["static_stiffness"] = compare_static(laws, wf.orthotropic_law, wf.seed1);

  StrengthAgreement strength;
  if (opt.griffith) {
    std::fprintf(stderr, "[compare 5/6] the square array: orthotropic law; K_Ic, a0 from the large sample only\n");
    strength = compare_strength(opt, wf.law, j);
  }
  put_agreement(strength, j);
  j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  output::write_text(opt.out + "/compare.json", j.dump(2) + "\n");
  output::write_text(opt.out + "/report.md", compare_report(j));
  std::fprintf(stderr, "compare done in %.1f s; outputs in %s\n", j["wall_s"].get<double>(), opt.out.c_str());
  return j;
}

}  // namespace granlab::compare
